# The Hoover Ba beam (examples/hoover/mesh_Ba.yaml: D = 215 mm, EVSB grains, 107.5 mm band; 313,218 DOFs)
# under CMOD control with the consistent tangent (GMRES preconditioned by the secant's Cholesky factors),
# switched to energy release control after the peak (the Ba tangent row of doc/performance.md).
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.215
    Thickness: 0.04
    Span: 0.46784
    Overhang: 0.02408
    Notch Depth: 0.0645
    Notch Width: 0.0
    Band Width: 0.1075
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.01
    Aggregate Volume Fraction: 0.7
    Seed: 1
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
    Tangent Stall Iterations: 6  # give up a cycling tangent attempt early (Ca: attempts that ran all 20 Tangent Iterations cost 5-20 min each)
  Output:
    Checkpoint Interval: 2
    File: run_Ba_tangent.h5
    Plot: false
  Loading:
    Control: CMOD
    Dissipation Control: After Peak
    Damage Increment Target: 0.8
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-06
    Maximum Increment: 1.0e-05
    Maximum Steps: 400

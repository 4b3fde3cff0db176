# The Hoover Da beam (examples/hoover/mesh_Da.yaml: D = 40 mm, EVSB grains, 80 mm band; 17,916 DOFs) under
# CMOD control with the consistent tangent (GMRES preconditioned by the secant's Cholesky factors), switched to
# energy release control after the peak (the Da tangent row of doc/performance.md).
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0.012
    Notch Width: 0.0
    Band Width: 0.08
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.010
    Aggregate Volume Fraction: 0.7
    Seed: 1
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    Checkpoint Interval: 5
    File: run_Da_tangent.h5
    Plot: false
  Loading:
    Control: CMOD
    Dissipation Control: After Peak
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
    Maximum Steps: 400

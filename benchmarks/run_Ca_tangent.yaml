# The Hoover Ca beam (examples/hoover/mesh_Ca.yaml: D = 93 mm, EVSB grains, 80 mm band; 65,688 DOFs) under
# CMOD control with the consistent tangent (GMRES preconditioned by the secant's Cholesky factors), switched to
# energy release control after the peak (the Ca tangent row of doc/performance.md).
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.093
    Thickness: 0.04
    Span: 0.202368
    Overhang: 0.010416
    Notch Depth: 0.0279
    Notch Width: 0.0
    Band Width: 0.08
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.01
    Aggregate Volume Fraction: 0.7
    Seed: 1
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    Checkpoint Interval: 5
    File: run_Ca_tangent.h5
    Plot: false
  Loading:
    Control: CMOD
    Dissipation Control: After Peak
    Damage Increment Target: 0.8  # steer the increments by the damage limit (2026-12-16: half the cut-backs)
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-06
    Maximum Increment: 1.0e-05
    Maximum Steps: 400

# The Hoover Ca beam (examples/hoover/mesh_Ca.yaml: D = 93 mm, EVSB grains, 80 mm band; 65,688 DOFs) as a
# CMOD-controlled run, secant with CG+Cholesky (the Ca row of doc/performance.md; for the tangent row set
# Stiffness: Tangent and Linear Solver: GMRES+Cholesky).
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
    Linear Solver: CG+Cholesky
  Output:
    Checkpoint Interval: 5
    File: run_Ca.h5
    Plot: false
  Loading:
    Control: CMOD
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-06
    Maximum Increment: 1.0e-05
    Maximum Steps: 400

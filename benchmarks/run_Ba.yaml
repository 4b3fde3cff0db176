# The Hoover Ba beam (examples/hoover/mesh_Ba.yaml: D = 215 mm, EVSB grains, 107.5 mm band) as a
# CMOD-controlled run, secant with CG+Cholesky (the Ba row of doc/performance.md; for the tangent row set
# Stiffness: Tangent and Linear Solver: GMRES+Cholesky).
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
    Linear Solver: CG+Cholesky
  Output:
    Checkpoint Interval: 2
    File: run_Ba.h5
    Plot: false
  Loading:
    Control: CMOD
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-06
    Maximum Increment: 1.0e-05
    Maximum Steps: 400

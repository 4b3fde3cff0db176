# A geometry of the tiny test study (study_tiny.yaml): the coarse notched beam of
# tests/app/run_lean_notched.yaml (D = 40 mm, a0 = 0.3 D, grains 6-10 mm, 50 mm band) under CMOD control,
# to 50 % post-peak, a checkpoint every 2 steps (a killed study continues from it).
mesofrac:
  Job: run
  Specimen:
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0.012
    Band Width: 0.05
  Meso-Structure:
    Minimum Grain Diameter: 0.006
    Maximum Grain Diameter: 0.010
    Node Spacing: 0.006
    Interface Node Spacing: 0.008
    Seed: 4
  Finite Elements:
    Element Size: 0.008
  Loading:
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Dissipation Control: After Peak
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
    Stop Fraction: 0.5
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    File: beam_notched.h5
    Plot: false
    Checkpoint Interval: 2

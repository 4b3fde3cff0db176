# The tiny notched beam of the run regression (D = 40 mm, coarse grains, 20 mm band; 2,886 DOFs) under
# load control, then energy release control after the peak, with backtracking: the stability table's
# row that stopped at a 47 % load drop (every Newton attempt of step 47 cycling just above the tolerance,
# softening contacts unloaded by the full step) and, with Solver/Unloading Checks, runs to 30 % post-peak.
mesofrac:
  Job: run
  Specimen:
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0.012
    Band Width: 0.02
  Meso-Structure:
    Minimum Grain Diameter: 0.006
    Maximum Grain Diameter: 0.01
    Node Spacing: 0.006
    Interface Node Spacing: 0.008
    Seed: 4
  Finite Elements:
    Element Size: 0.008
  Loading:
    Control: Load
    Initial Increment: 50.0
    Maximum Increment: 200.0
    Minimum Increment: 0.001
    Maximum Control: 1.0e9
    Dissipation Control: After Peak
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Stop Fraction: 0.3
  Solver:
    Stiffness: Tangent
    Line Search: Backtrack
    Linear Solver: GMRES+Cholesky
    Linear Tolerance: 1.0e-9
    Linear Maximum Iterations: 100
    Unloading Checks: 3
  Output:
    File: run_unloading_checks.h5
    Plot: false
    Checkpoint Interval: 2
    State Interval: 5

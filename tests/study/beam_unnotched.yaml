# A geometry of the tiny test study (study_tiny.yaml): the coarse unnotched beam of
# tests/app/run_unnotched_crack.yaml (four 12 mm gauges, gauge control, energy release control after
# the peak, to 40 % post-peak), a checkpoint every 2 steps.
mesofrac:
  Job: run
  Specimen:
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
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
    Control: Gauge
    Gauge Length: 0.012
    Gauge Count: 4
    CMOD Gauge Length: 0.02
    Dissipation Control: After Peak
    Initial Increment: 5.0e-8
    Minimum Increment: 1.0e-11
    Maximum Increment: 2.0e-6
    Stop Fraction: 0.6
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    File: beam_unnotched.h5
    Plot: false
    Checkpoint Interval: 2

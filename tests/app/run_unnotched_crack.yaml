# The coarse unnotched beam of run_gauge.yaml (D = 40 mm, grains 6-10 mm, 50 mm band, four 12 mm
# gauges) under gauge control, the tangent and energy release control after the peak, to 40 %
# post-peak: the crack must form at mid-span. With free interface rotations it formed at the band
# edge (95 % of the energy at |x| = 20-25 mm, all gauges closed, peak 2215 N); with the slaved default
# 94 % of the energy lies within 10 mm of mid-span (peak 3000 N, sigma_N = 6.1 MPa).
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
    File: run_unnotched_crack.h5
    Plot: false
    Checkpoint Interval: 0

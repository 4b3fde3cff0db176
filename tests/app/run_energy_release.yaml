# The tiny notched beam of the run regression (D = 40 mm, coarse grains, 20 mm band; 2,886 DOFs), with the
# default slaved interface rotations, to 30 % post-peak with the tangent and energy release control after
# the peak, through a CMOD snap-back (0.1176 -> 0.1040 mm, steps 32-44, while the load falls 742 -> 632 N).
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
    Maximum Grain Diameter: 0.010
    Node Spacing: 0.006
    Interface Node Spacing: 0.008
    Seed: 4
  Finite Elements:
    Element Size: 0.008
  Loading:
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
    Stop Fraction: 0.3
    Dissipation Control: After Peak
  Solver:
    Linear Tolerance: 1.0e-9
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    # A GMRES solve that needs more than 100 iterations is the sign of a step that diverges: with the
    # default 1000 the failing attempts took most of the time (free rotations: 4.6 of 7.4 min, same path).
    Linear Maximum Iterations: 100
  Output:
    File: run_energy_release.h5
    Plot: false
    Checkpoint Interval: 1
    State Interval: 5

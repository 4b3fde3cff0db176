# The tiny notched beam of the run regression (tests/app/run_tiny.yaml) to 30 % of its peak on the
# softening branch: the command line and a program linking mesofrac::run break it on 2 ranks.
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
    # The gold values and this beam's path (its CMOD snap-back) were measured with free interface
    # rotations; with the default (Slaved) the 20 mm band is stiffer (peak 1281 N instead of 1069 N)
    # and the run needs about twice the Newton iterations.
    Interface Rotations: Free
  Loading:
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
    Stop Fraction: 0.3
  Solver:
    Linear Tolerance: 1.0e-9
  Output:
    File: run_tiny_to_30.h5
    State Interval: 5

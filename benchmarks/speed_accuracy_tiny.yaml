# The tiny notched beam of the run regression (D = 40 mm, coarse grains) with a 40 mm band (the 20 mm
# band of the regression stops at CMOD 0.135 mm, see doc/validation.md), secant with CG+Cholesky: the base input
# of benchmarks/speed_accuracy.py (each knob changed in turn, per seed).
mesofrac:
  Job: run
  Specimen:
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0.012
    Band Width: 0.04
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
  Solver:
    Linear Tolerance: 1.0e-9
    Linear Solver: CG+Cholesky
  Output:
    File: speed_accuracy_tiny.h5
    State Interval: 5

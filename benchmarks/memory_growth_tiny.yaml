# The tiny notched beam of the test suite in small steps (several hundred), for memory_growth.py:
# no state saved but the peak and the last (a State Interval beyond the steps), no checkpoints, no plots.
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
    Interface Rotations: Free
  Loading:
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-7
    Maximum Increment: 4.0e-7
    Stop Fraction: 0.5
    Maximum Steps: 600
  Solver:
    Linear Tolerance: 1.0e-9
  Output:
    File: memory_growth_tiny.h5
    State Interval: 100000
    Checkpoint Interval: 0
    Plot: false

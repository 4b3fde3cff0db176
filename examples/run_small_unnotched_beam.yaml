# A small unnotched beam broken under gauge control (the largest opening of 5 adjacent 4 mm
# bottom gauges, EVSB 2015 section 4): Hoover D-size geometry without notch, coarse grains, a narrow
# band. Material strength and fracture energy are placeholders until identification.
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0.0
    Band Width: 0.024
  Meso-Structure:
    Minimum Grain Diameter: 0.005
    Maximum Grain Diameter: 0.010
    Node Spacing: 0.005
    Interface Node Spacing: 0.006
    Seed: 3
  Finite Elements:
    Element Size: 0.006
  Loading:
    Control: Gauge
    Gauge Length: 0.004
    Gauge Count: 5
    Plate Width: 0.008
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
  Solver:
    Linear Solver: CG+MueLu
  Output:
    File: results/run_small_unnotched_beam.h5
    State Interval: 5

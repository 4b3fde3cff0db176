# A small notched beam broken under CMOD control (about 20 s on 2 ranks): Hoover D-size
# geometry (D = 40 mm, S = 2.176 D, a0 = 0.3 D) with coarse grains and a narrow band so that it
# runs quickly. Material strength and fracture energy are placeholders until identification.
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0.012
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
    Control: CMOD
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
  Solver:
    Linear Solver: CG+Cholesky
  Output:
    File: run_small_notched_beam.h5
    State Interval: 5

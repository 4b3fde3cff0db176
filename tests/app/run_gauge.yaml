# A tiny unnotched beam under gauge control (D = 40 mm, coarse grains, 50 mm band, four 12 mm
# gauges along the bottom), a few steps before the peak: the control follows the largest gauge.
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
    Initial Increment: 5.0e-8
    Minimum Increment: 1.0e-11
    Maximum Increment: 2.0e-6
    Maximum Steps: 6
  Output:
    File: run_gauge.h5
    Plot: false
    Checkpoint Interval: 0

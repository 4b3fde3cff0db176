# The coarse unnotched beam of run_unnotched_crack.yaml with a 26 mm band (its edge at 70 % of the
# mid-span moment) and two 12 mm gauges, to 60 % post-peak, with `Interface Contacts: Elastic`: the
# crack must form at mid-span (all the dissipated energy within 10 mm of it, peak 2962 N), and no
# elastic interface contact may hold a crack. With the default (Damaging, run_band_edge_warning.yaml)
# 51 % of the energy went into the contacts between grains and interface particles (the flat band
# edge) and 79 % lay within 10 mm of mid-span (peak 2867 N).
mesofrac:
  Job: run
  Specimen:
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Band Width: 0.026
  Meso-Structure:
    Minimum Grain Diameter: 0.006
    Maximum Grain Diameter: 0.010
    Node Spacing: 0.006
    Interface Node Spacing: 0.008
    Seed: 4
  Finite Elements:
    Interface Contacts: Elastic
    Element Size: 0.008
  Loading:
    Plate Width: 0.008
    Control: Gauge
    Gauge Length: 0.012
    Gauge Count: 2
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
    File: run_unnotched_narrow_band.h5
    Plot: false
    Checkpoint Interval: 0

# run_unnotched_narrow_band.yaml with `Interface Contacts: Damaging`: the crack grows along the band
# edge, and the run must say so (the band-edge check: more than 10 % of the dissipated energy within
# d_max/2 of the edges in a saved state past the peak). Its last checkpoint, with damaged interface
# contacts, is refused by a run that keeps them elastic (check_restart_refused.py).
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
    Interface Contacts: Damaging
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
    Stop Fraction: 0.8
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    File: run_band_edge_warning.h5
    Plot: false
    Checkpoint Interval: 4
    State Interval: 2

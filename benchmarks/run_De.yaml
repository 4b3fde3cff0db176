# The Hoover De beam (unnotched, D = 40 mm, EVSB grains, 80 mm band) under gauge control, the
# tangent and energy release control after the peak.
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0
    Band Width: 0.08
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.010
    Aggregate Volume Fraction: 0.7
    Seed: 1
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    Checkpoint Interval: 5
    File: run_De.h5
    Plot: false
  Loading:
    Control: Gauge
    Gauge Length: 0.012
    Gauge Count: 5
    CMOD Gauge Length: 0.02
    Dissipation Control: After Peak
    Plate Width: 0.008
    Initial Increment: 2.0e-7
    Minimum Increment: 1.0e-11
    Maximum Increment: 2.0e-6
    Maximum Steps: 400

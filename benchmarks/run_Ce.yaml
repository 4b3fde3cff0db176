# The Hoover Ce beam (unnotched, D = 93 mm, EVSB grains, 80 mm band; examples/hoover/mesh_Ce.yaml) under
# gauge control (5 bottom gauges of 12 mm), the tangent, energy release control after the peak and the
# damage increment target (the Ce row of doc/performance.md).
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.093
    Thickness: 0.04
    Span: 0.202368
    Overhang: 0.010416
    Notch Depth: 0
    Notch Width: 0.0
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
    Tangent Stall Iterations: 6  # give up a cycling tangent attempt early (Ca: attempts that ran all 20 Tangent Iterations cost 5-20 min each)
    Out-of-Balance Reference: Largest Load  # past 70 % of the peak the Current Load criterion stalled Ce's steps 76-78 (doc/validation.md)
  Output:
    Checkpoint Interval: 3
    File: run_Ce.h5
    Plot: false
  Loading:
    Control: Gauge
    Gauge Length: 0.012
    Gauge Count: 5
    CMOD Gauge Length: 0.02
    Dissipation Control: After Peak
    Damage Increment Target: 0.8
    Plate Width: 0.008
    Initial Increment: 2.0e-7
    Minimum Increment: 1.0e-11
    Maximum Increment: 2.0e-6
    Maximum Steps: 400

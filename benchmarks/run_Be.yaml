# The Hoover Be beam (unnotched, D = 215 mm, EVSB grains, 107.5 mm band; examples/hoover/mesh_Be.yaml) under
# gauge control (8 bottom gauges of 12 mm, 96 mm of the 107.5 mm band), the tangent, energy release control after the peak and the
# damage increment target (the Be row of doc/performance.md; EVSB 2015 report that Be failed right after the peak, a snap-back).
# With the interface contacts damaging (the default) this 107.5 mm band cracked at its edge (x = -53 mm, 54 % of
# the energy in the contacts with interface particles by step 30), and so did a Ce run with a D/2 band: their
# facets tile the interface plane, a flat weak path. Here they are elastic; the run warns if they hold a crack
# (doc/validation.md, known limitations, unnotched beams).
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.215
    Thickness: 0.04
    Span: 0.46784
    Overhang: 0.02408
    Notch Depth: 0
    Notch Width: 0.0
    Band Width: 0.1075
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.010
    Aggregate Volume Fraction: 0.7
    Seed: 1
  Finite Elements:
    Interface Contacts: Elastic
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
    Tangent Stall Iterations: 6  # give up a cycling tangent attempt early (Ca: attempts that ran all 20 Tangent Iterations cost 5-20 min each)
    Out-of-Balance Reference: Largest Load  # past 70 % of the peak the Current Load criterion stalled Ce's steps 76-78 (doc/validation.md)
  Output:
    Checkpoint Interval: 2
    File: run_Be.h5
    Plot: false
  Loading:
    Control: Gauge
    Gauge Length: 0.012
    Gauge Count: 8
    CMOD Gauge Length: 0.02
    Dissipation Control: After Peak
    Damage Increment Target: 0.8
    Plate Width: 0.008
    Initial Increment: 2.0e-7
    Minimum Increment: 1.0e-11
    Maximum Increment: 2.0e-6
    Maximum Steps: 400

# The tiny notched beam of run_tiny.yaml (20 mm band, two grains wide) with `Interface Contacts:
# Elastic`: the notch crack's process zone reaches the interface contacts, which then hold it (the
# beam got 3.3 times too strong: 3562 N against 1069 N with them damaging, and stalled at step 24).
# The run must warn at a saved state where they hold a crack: one of them past a damage of 0.9 under
# its law, and more than 10 % of the energy they would have dissipated under it (step 12: 3, 53 %).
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
    Interface Contacts: Elastic
    # The gold values and this beam's path (its CMOD snap-back) were measured with free interface
    # rotations; with the default (Slaved) the 20 mm band is stiffer (peak 1281 N instead of 1069 N)
    # and the run needs about twice the Newton iterations.
    Interface Rotations: Free
  Loading:
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
    Stop Fraction: 0.7
    Maximum Steps: 14
  Solver:
    Linear Tolerance: 1.0e-9
  Output:
    File: run_held_crack.h5
    State Interval: 2
    Plot: false

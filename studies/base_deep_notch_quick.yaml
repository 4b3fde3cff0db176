# base_deep_notch.yaml with failed tangent attempts given up sooner (an option, not used by the studies:
# Solver/Tangent Check Iteration 3 (an attempt whose out-of-balance after 3 Newton iterations is not below
# the one after the first is cut back at once, instead of running the stall rule's 6 and its rescue's 6)
# and Loading/Damage Increment Target 0.8 (the increments steered by the damage limit instead of 1.5x
# growth and halving). Measured side by side on the D beams in studies/attempt_rule: 0.55 of the time, the
# same P_max to 0.13 %; on the C beams it stopped 3 of 7 runs early). See doc/validation.md, "Giving up failed
# tangent attempts sooner".
mesofrac:
  Job: run
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.010
    Aggregate Volume Fraction: 0.7
    Seed: 1
  Finite Elements:
    Grading Ratio: 1.3  # hex8 growing away from the band (Ca: 0.70 of the time, the same response within 0.6 %)
    Maximum Element Size: 0.02
  Solver:
    Tangent Check Iteration: 3
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    Checkpoint Interval: 5
    Plot: false
  Loading:
    Damage Increment Target: 0.8
    Control: CMOD
    Dissipation Control: After Peak
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
    Maximum Steps: 400

# The run input of the deep-notch Hoover beams in the studies (Study/Base Input): everything but the
# Specimen, which each item takes from its geometry (benchmarks/run_Da_tangent.yaml without its Specimen):
# CMOD control, the tangent, energy release control after the peak, to 30 % post-peak.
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
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    Checkpoint Interval: 5
    Plot: false
  Loading:
    Control: CMOD
    Dissipation Control: After Peak
    Control Fallback: true  # an energy release step stalled at its minimum is tried under the control (doc/validation.md)
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
    Maximum Steps: 400

# The EVSB 2015 random field: grafted Gauss-Weibull marginal (m = 24, s1 = 0.486, h_gr = 0.364,
# delta_G = 0.25; mean ~ 1, CoV ~ 0.25), correlation exp(-(d/l_c)^2) with l_c = 80 mm, a
# 79 x 59 x 14 grid at spacing l_c/3 (the same grid in units of l_c as the 40 mm library, so the same
# 5,285 modes for 99 % of the trace, with the separable Nataf length fit),
# 24 LHS-mean realizations with correlation control of the leading modes.
#
#   mesofrac field lc80.yaml
#
# evaluates realizations 0-3 on the grid nodes and writes lc80.h5 (the studies build it themselves).
mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.08, 0.08, 0.08]
    Trace Fraction: 0.99
    Nataf Correction: Fitted Length
    Grid:
      Origin: [-0.52, 0.0, 0.0]
      Node Counts: [79, 59, 14]
      Spacing Fraction: 0.3333333333333333
    Marginal:
      Type: Grafted Gauss-Weibull
      Weibull Modulus: 24
      Weibull Scale: 0.486
      Graft Point: 0.364
      Gaussian Standard Deviation: 0.25
  Realizations:
    Count: 24
    Sampling: LHS-mean
    Seed: 2015
  Evaluation:
    Points: Field Grid
    Realizations: [0, 1, 2, 3]
  Output:
    File: lc80.h5
    Plot: false
    Plot Slice z: 0.02

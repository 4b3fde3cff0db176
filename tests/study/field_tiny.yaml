# The field library of the tiny test study: 8 LHS realizations, l_c = 40 mm, on a grid covering
# the tiny beams (as tests/app/field_grid.yaml).
mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.04, 0.04, 0.04]
    Grid:
      Origin: [-0.12, 0.0, 0.0]
      Node Counts: [19, 13, 4]
    Marginal:
      Type: Grafted Gauss-Weibull
  Realizations:
    Count: 8
    Sampling: LHS-mean
    Seed: 7
  Evaluation:
    Points: Grid
    Realizations: [0, 5]
    Grid:
      Origin: [-0.11, 0.003, 0.002]
      Spacing: [0.004, 0.004, 0.01]
      Node Counts: [55, 40, 4]
  Output:
    File: field_tiny.h5
    Plot: false
    Plot Slice z: 0.02

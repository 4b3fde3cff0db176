# Small field for the regression tests: evaluated off the EOLE nodes on a finer grid.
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
    File: field_grid.h5
    Plot: true
    Plot Slice z: 0.02

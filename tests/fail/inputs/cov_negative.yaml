mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.04, 0.04, 0.04]
    Marginal:
      Gaussian Standard Deviation: -0.25
    Grid:
      Node Counts: [12, 9, 3]
  Realizations:
    Count: 8
  Evaluation:
    Points: Field Grid
  Output:
    File: out.h5
    Plot: false

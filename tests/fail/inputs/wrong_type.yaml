mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.04, 0.04, 0.04]
    Grid:
      Node Counts: [12, 9, 3]
  Realizations:
    Count: many
  Evaluation:
    Points: Field Grid
  Output:
    File: out.h5
    Plot: false

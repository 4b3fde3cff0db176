# The Output block has lost its indentation: it is a second top-level key, which Teuchos' reader
# would drop without a word.
mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.04, 0.04, 0.04]
    Grid:
      Node Counts: [12, 9, 3]
  Realizations:
    Count: 8
  Evaluation:
    Points: Field Grid
Output:
  File: out.h5
  Plot: false

# A key meant for Output written at the top level: Teuchos' reader drops top-level values silently.
mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.04, 0.04, 0.04]
    Grid:
      Node Counts: [12, 9, 3]
  Realizations:
    Count: 8
  Output:
    File: out.h5
    Plot: false
Plot: false

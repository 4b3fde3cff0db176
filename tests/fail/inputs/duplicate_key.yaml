# The Field block given twice: the second would silently replace the first.
mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.04, 0.04, 0.04]
    Grid:
      Node Counts: [12, 9, 3]
  Field:
    Correlation Lengths: [0.08, 0.08, 0.08]
  Output:
    File: out.h5
    Plot: false

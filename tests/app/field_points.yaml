# Small field evaluated at points read from a file (as facet centroids will be).
mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.05, 0.04, 0.03]
    Normalize Variance: true
    Grid:
      Origin: [-0.12, 0.0, 0.0]
      Node Counts: [16, 13, 5]
    Marginal:
      Type: Standard Normal
  Realizations:
    Count: 6
    Sampling: Monte Carlo
    Seed: 11
  Evaluation:
    Points: File
    Points File: points.csv
  Output:
    File: field_points.h5
    Plot: true

mesofrac:
  Job: field
  Field:
    Correlation Lengths: [0.04, 0.04, 0.04]

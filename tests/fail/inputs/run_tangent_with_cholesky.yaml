mesofrac:
  Job: run
  Specimen:
    Depth: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Band Width: 0.02
    Notch Depth: 0.012
  Solver:
    Stiffness: Tangent
    Linear Solver: Cholesky

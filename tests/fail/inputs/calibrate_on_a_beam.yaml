mesofrac:
  Job: calibrate
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.0045
    Band Width: 0.04

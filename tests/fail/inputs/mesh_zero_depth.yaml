mesofrac:
  Job: mesh
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.0
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.0045
    Notch Depth: 0.012
    Band Width: 0.04
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.010
  Output:
    File: out.h5
    Plot: false

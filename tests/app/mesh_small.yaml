# Small notched beam for the regression tests (a size-D beam with a 40 mm band, smaller grains).
mesofrac:
  Job: mesh
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.04
    Thickness: 0.03
    Span: 0.08704
    Overhang: 0.0045
    Notch Depth: 0.012
    Notch Width: 0.001
    Band Width: 0.04
  Meso-Structure:
    Minimum Grain Diameter: 0.003
    Maximum Grain Diameter: 0.008
    Aggregate Volume Fraction: 0.7
    Node Spacing: 0.003
    Seed: 3
  Output:
    File: mesh_small.h5
    Plot: true
    Plot Slice z: 0.015

# The starting point of the identification test: beam_notched.yaml with f_t and G_t 15 % off the defaults
# with which the synthetic "measured" means were computed (study_tests.py identify).
mesofrac:
  Job: run
  Specimen:
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0.012
    Band Width: 0.05
  Meso-Structure:
    Minimum Grain Diameter: 0.006
    Maximum Grain Diameter: 0.010
    Node Spacing: 0.006
    Interface Node Spacing: 0.008
    Seed: 4
  Material:
    Tensile Strength: 2.875e6  # 1.15 x the default: where the identification starts
    Tensile Fracture Energy: 25.5  # 0.85 x
  Finite Elements:
    Element Size: 0.008
  Loading:
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Dissipation Control: After Peak
    Initial Increment: 2.0e-6
    Maximum Increment: 1.0e-5
    Stop Fraction: 0.5
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    File: identify_start.h5
    Plot: false
    Checkpoint Interval: 2

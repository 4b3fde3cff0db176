# A Hoover Da beam with a 30 mm band (EVSB grains, seed 2) has two particles whose own 6x6 block is
# singular (local mechanisms, held by springs along the null direction). Their self-weight along
# that direction was an out-of-balance that no iteration removed: the self-weight step failed after
# 80 Newton iterations (relative out-of-balance 8.75e-4). The springs now take those loads, as
# supports take their reactions: the self-weight step and the first step converge. (That
# meso-structure is of interface particles at the FE nodes only, Interface Subdivision 1; the
# default grid gives other grains, without such particles.)
mesofrac:
  Job: run
  Specimen:
    Type: Three-Point Bend Beam
    Depth: 0.04
    Thickness: 0.04
    Span: 0.08704
    Overhang: 0.00448
    Notch Depth: 0.012
    Band Width: 0.03
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.010
    Aggregate Volume Fraction: 0.7
    Seed: 2
    Interface Subdivision: 1
  Solver:
    Stiffness: Tangent
    Linear Solver: GMRES+Cholesky
    Linear Maximum Iterations: 100
  Output:
    File: run_mechanism_self_weight.h5
    Plot: false
  Loading:
    Plate Width: 0.008
    CMOD Gauge Length: 0.012
    Initial Increment: 2.0e-6
    Maximum Steps: 1

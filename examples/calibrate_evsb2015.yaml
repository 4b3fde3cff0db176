# E_c and alpha of the discrete model that give the EVSB 2015 macroscopic constants (E = 36.5 GPa,
# nu = 0.19, E_a = 3 E_c) on a 60 mm prism with the EVSB grains (d 2-10 mm, v_a = 0.7).
#
#   mesofrac calibrate examples/calibrate_evsb2015.yaml
mesofrac:
  Job: calibrate
  Specimen:
    Type: Prism
    Length: 0.06
    Depth: 0.06
    Thickness: 0.06
  Meso-Structure:
    Minimum Grain Diameter: 0.002
    Maximum Grain Diameter: 0.010
    Aggregate Volume Fraction: 0.7
    Seed: 1
  Calibration:
    Target Young Modulus: 36.5e9
    Target Poisson Ratio: 0.19
    Aggregate To Matrix Modulus Ratio: 3.0

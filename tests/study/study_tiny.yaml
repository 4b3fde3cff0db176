# The tiny test study: two geometries (a notched and an unnotched coarse beam, given as run inputs) x
# two grain seeds, and two realizations of a field library (built by the study) with the grains of seeds 4 and 5.
mesofrac:
  Job: study
  Study:
    Geometries: [beam_notched.yaml, beam_unnotched.yaml]
    Seeds: [4, 5]
    Random Fields:
      Field Inputs: [field_tiny.yaml]  # the study builds the library once (study_tiny/fields/field_tiny.h5)
      Realizations: 2
      First Seed: 4
    Directory: study_tiny

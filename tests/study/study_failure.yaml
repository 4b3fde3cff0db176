# A study with an item that cannot run: the stochastic run of beam_off_field.yaml (its band lies off the
# field grid). It is recorded as failed with its reason; the other three runs complete.
mesofrac:
  Job: study
  Study:
    Geometries: [beam_notched.yaml, beam_off_field.yaml]
    Seeds: [4]
    Random Fields:
      Libraries: [field_tiny.h5]
      Realizations: 1
      First Seed: 4
    Directory: study_failure

# The stochastic study of the D beams (EVSB 2015 section 4), so far the deep notch (Da) and the unnotched
# beam (De) with the l_c = 40 mm field: realization i with the grains of seed 1 + i, the same grains as the
# deterministic study's seeds (studies/deterministic_D), so each pair differs by the field alone.
#   cd studies/fields && mesofrac field lc40.yaml     (2 s; the library is not kept in the repository)
#   cd studies/stochastic_D && mesofrac study study.yaml
# (Random Fields/Field Inputs: [../fields/lc40.yaml] would have the study build it into results/fields.)
mesofrac:
  Job: study
  Study:
    Base Input: ../base_deep_notch.yaml
    Shallow Base Input: ../base_shallow_notch.yaml
    Geometries: [Da, De]
    Random Fields:
      Libraries: [../fields/lc40.h5]
      Realizations: 8
      First Seed: 1
    Directory: results

# The deterministic study of the D beams (D = 40 mm, EVSB 2015 section 3): the four Hoover geometries Da,
# Dc, Dd, De, ten grain seeds each (H = 1), with the placeholder f_t and G_t of the defaults.
#   cd studies/deterministic_D && mesofrac study study.yaml     (resumable; the summaries in results/ are kept)
mesofrac:
  Job: study
  Study:
    Base Input: ../base_deep_notch.yaml
    Shallow Base Input: ../base_shallow_notch.yaml
    Geometries: [Da, Dc, Dd, De]
    Seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    Directory: results

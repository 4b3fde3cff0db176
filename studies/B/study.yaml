# The deterministic study of the B beams (D = 215 mm; EVSB 2015 section 3) with the placeholder f_t and G_t:
# the four Hoover geometries Ba, Bc, Bd, Be (there is no Bb) with ten grain seeds each, the base inputs of
# the D and C studies (../base_deep_notch.yaml for Ba, ../base_shallow_notch.yaml for the others). A B run
# takes hours on one core (doc/validation.md), so the study grows an item at a time over several sessions:
# an interrupted run continues from its checkpoint (every 5 steps), the summaries in results/items are kept.
#   cd studies/B && mesofrac study study.yaml --list          (the items and their numbers)
#   cd studies/B && mesofrac study study.yaml --item N        (one run; again to continue it)
#   mesofrac study study.yaml --aggregate && mesofrac plot results/study.h5
mesofrac:
  Job: study
  Study:
    Base Input: ../base_deep_notch.yaml
    Shallow Base Input: ../base_shallow_notch.yaml
    Geometries: [Ba, Bc, Bd, Be]
    Seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    Directory: results

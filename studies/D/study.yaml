# The studies of the D beams (D = 40 mm; EVSB 2015 sections 3 and 4) with the placeholder f_t and G_t:
# deterministic, the four Hoover geometries Da, Dc, Dd, De with ten grain seeds each (H = 1); stochastic,
# realization i of the l_c = 40 mm field with the grains of seed 1 + i (those of the deterministic seed of
# that number, so each such pair differs by the field alone), 8 realizations per geometry. All 72 are done
# (the summaries in results/items); raise Realizations (up to 24) or add ../fields/lc80.yaml and start it
# again to grow it. It builds the field library itself (results/fields: 6 MB, 2 s, not kept).
#   cd studies/D && mesofrac study study.yaml      (resumable; the summaries in results/items are kept)
#   mesofrac plot results/study.h5
mesofrac:
  Job: study
  Study:
    Base Input: ../base_deep_notch.yaml
    Shallow Base Input: ../base_shallow_notch.yaml
    Geometries: [Da, Dc, Dd, De]
    Seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    Random Fields:
      Field Inputs: [../fields/lc40.yaml]
      Realizations: 8
      First Seed: 1
    Directory: results

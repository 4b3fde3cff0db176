# The studies of the D beams (D = 40 mm; EVSB 2015 sections 3 and 4) with the placeholder f_t and G_t:
# deterministic, the four Hoover geometries Da, Dc, Dd, De with ten grain seeds each (H = 1); stochastic,
# realization i of the l_c = 40 mm and of the l_c = 80 mm field with the grains of seed 1 + i (those of the
# deterministic seed of that number for i < 10, so each such pair differs by the field alone), 24
# realizations per geometry and field: 232 runs, all done (the summaries in results/items; about 7 core-hours).
# It builds the field libraries itself (results/fields: 2 x 1.2 MB, 1 s, not kept).
#   cd studies/D && mpirun --allow-run-as-root -np 2 mesofrac study study.yaml   (resumable)
#   mesofrac plot results/study.h5        (figures and results/study_findings.md)
mesofrac:
  Job: study
  Study:
    Base Input: ../base_deep_notch.yaml
    Shallow Base Input: ../base_shallow_notch.yaml
    Geometries: [Da, Dc, Dd, De]
    Seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    Random Fields:
      Field Inputs: [../fields/lc40.yaml, ../fields/lc80.yaml]
      Realizations: 24
      First Seed: 1
    Directory: results

# The deterministic study of the C beams (D = 93 mm; EVSB 2015 section 3) with the placeholder f_t and G_t:
# the four Hoover geometries Ca, Cc, Cd, Ce (there is no Cb) with ten grain seeds each, the base inputs of
# the D study (../base_deep_notch.yaml for Ca, ../base_shallow_notch.yaml for the others; the quicker bases
# ../base_*_notch_quick.yaml stopped 3 of their first 7 C runs early, these none of their first 5:
# doc/validation.md). About 9 core-hours in all (6-38 min a run; median 11 min notched, 23 min Ce), so it
# grew over several sessions: the summaries in results/items are kept, and the same command continues it.
#   cd studies/C && mpirun --allow-run-as-root -np 2 mesofrac study study.yaml   (two runs at a time)
#   mesofrac plot results/study.h5
mesofrac:
  Job: study
  Study:
    Base Input: ../base_deep_notch.yaml
    Shallow Base Input: ../base_shallow_notch.yaml
    Geometries: [Ca, Cc, Cd, Ce]
    Seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    Directory: results

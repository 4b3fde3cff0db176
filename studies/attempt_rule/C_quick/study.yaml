# The first C runs with the quick base inputs (2026-12-22, third session: the C study was begun with them, then
# returned to the D study's bases after 3 of these 7 runs stopped early, Cc seed 2 at 99.6 % of its peak, where
# the D bases had completed 5 of 5; doc/validation.md, "Giving up failed tangent attempts sooner"). Kept as the
# record of that comparison: against studies/C, item by item,
#   /usr/bin/python3 benchmarks/compare_study_settings.py studies/C/results/summaries.csv \
#       studies/attempt_rule/C_quick/results/summaries.csv --names "D bases,quick"
mesofrac:
  Job: study
  Study:
    Base Input: ../../base_deep_notch_quick.yaml
    Shallow Base Input: ../../base_shallow_notch_quick.yaml
    Geometries: [Ca, Cc, Cd, Ce]
    Seeds: [1, 2, 3]
    Directory: results

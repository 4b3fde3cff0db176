# Unit tests of mesofrac::study: the run summary's measures, the statistics, the summary file, the plan's split.
mesofrac_add_unit_test(study_summary test_run_summary.cpp LIBS mesofrac::study LABELS "unit;study")

# Unit tests of the application layer's pieces that are not whole jobs.
mesofrac_add_unit_test(app_remaining_time test_remaining_time.cpp LIBS mesofrac_app LABELS "unit;app")

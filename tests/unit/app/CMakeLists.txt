# Unit tests of the application layer's pieces that are not whole jobs.
mesofrac_add_unit_test(app_facet_field test_facet_field.cpp LIBS mesofrac_app LABELS "unit;app")

mesofrac_add_unit_test(input_schema test_schema.cpp LIBS mesofrac::input LABELS "unit;input")

mesofrac_add_unit_test(io_hdf5_and_atomic_output test_hdf5_and_atomic_output.cpp LIBS mesofrac::io LABELS "unit;io")

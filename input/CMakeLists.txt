mesofrac_add_library(input
  SOURCES src/input_error.cpp src/validators.cpp src/schema.cpp
  PUBLIC_DEPS mesofrac_teuchos)

add_subdirectory(geometry)
mesofrac_add_library(core
  SOURCES
    src/specimen.cpp
    src/fuller_grading.cpp
    src/neighbour_grid.cpp
    src/generator_placement.cpp
    src/meso_structure.cpp
    src/contact_kinematics.cpp
    src/csl_law.cpp
    src/hex8_element.cpp
    src/beam_hex_mesh.cpp
  PUBLIC_DEPS mesofrac::stochastic mesofrac::geometry)

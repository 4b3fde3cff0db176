cmake_minimum_required(VERSION 3.21)
project(mesofrac_consumer LANGUAGES C CXX)
find_package(mesofrac 0.1 REQUIRED)
# The stochastic library and a prism's meso-structure.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mesofrac::stochastic mesofrac::core)
# A fracture run through the library entry point.
add_executable(break_beam break_beam.cpp)
target_link_libraries(break_beam PRIVATE mesofrac::run)

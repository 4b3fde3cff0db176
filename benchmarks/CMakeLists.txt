add_executable(bench_stochastic bench_stochastic.cpp allocation_counter.cpp)
target_link_libraries(bench_stochastic PRIVATE mesofrac::stochastic MPI::MPI_CXX)
mesofrac_set_target_options(bench_stochastic)

# voro++ (Debian voro++-dev) for the side-by-side tessellation benchmark, when installed.
find_path(VORO_INCLUDE_DIR voro++/voro++.hh)
find_library(VORO_LIBRARY voro++)
add_executable(bench_meso bench_meso.cpp allocation_counter.cpp)
target_link_libraries(bench_meso PRIVATE mesofrac::core)
if(VORO_INCLUDE_DIR AND VORO_LIBRARY)
  target_compile_definitions(bench_meso PRIVATE MESOFRAC_HAVE_VORO)
  target_include_directories(bench_meso SYSTEM PRIVATE ${VORO_INCLUDE_DIR})
  target_link_libraries(bench_meso PRIVATE ${VORO_LIBRARY})
endif()
mesofrac_set_target_options(bench_meso)

add_executable(bench_elastic bench_elastic.cpp)
target_link_libraries(bench_elastic PRIVATE mesofrac::coupling MPI::MPI_CXX)
mesofrac_set_target_options(bench_elastic)

add_executable(bench_coupled_beam bench_coupled_beam.cpp)
target_link_libraries(bench_coupled_beam PRIVATE mesofrac::coupling MPI::MPI_CXX)
mesofrac_set_target_options(bench_coupled_beam)

add_executable(interface_stress interface_stress.cpp)
target_link_libraries(interface_stress PRIVATE mesofrac::coupling MPI::MPI_CXX)
mesofrac_set_target_options(interface_stress)

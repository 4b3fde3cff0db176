# Installs mesofrac into the build tree, builds an outside project against the install with
# find_package(mesofrac), and breaks the small notched beam through the library entry point on 2
# ranks: its history must equal the command line's for the same input bit for bit. The beam is the
# shipped example (examples/run_small_notched_beam.yaml: D = 40 mm, a0 = 0.3 D, coarse grains, to 30 %
# of the peak on the softening branch; about 2 min on 2 ranks each).
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install)
add_test(NAME package_install COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(package_install PROPERTIES LABELS package FIXTURES_SETUP mesofrac_installed)
add_test(NAME package_consumer_build
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/project
                 ${CMAKE_CURRENT_BINARY_DIR}/project-build --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
                 --test-command ${CMAKE_CURRENT_BINARY_DIR}/project-build/consumer)
set_tests_properties(package_consumer_build PROPERTIES LABELS package FIXTURES_REQUIRED mesofrac_installed
                     FIXTURES_SETUP mesofrac_consumer_built)

# The command line's run of the same input, on 2 ranks.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/beam)
file(MAKE_DIRECTORY ${dir})
configure_file(${PROJECT_SOURCE_DIR}/examples/run_small_notched_beam.yaml ${dir}/run_small_notched_beam.yaml COPYONLY)
mesofrac_add_mpi_test(package_cli_beam NP 2 COMMAND $<TARGET_FILE:mesofrac> run run_small_notched_beam.yaml
                      WORKING_DIRECTORY ${dir} LABELS "package;run" FIXTURES_SETUP mesofrac_cli_beam)
mesofrac_add_mpi_test(package_library_beam NP 2
                      COMMAND ${CMAKE_CURRENT_BINARY_DIR}/project-build/break_beam run_small_notched_beam.yaml run_small_notched_beam.h5
                      WORKING_DIRECTORY ${dir} LABELS "package;run"
                      FIXTURES_REQUIRED "mesofrac_consumer_built;mesofrac_cli_beam")

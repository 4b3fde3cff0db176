# Installs mesofrac into the build tree and builds a tiny outside project against the install
# with find_package(mesofrac).
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install)
add_test(NAME package_install COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(package_install PROPERTIES LABELS package FIXTURES_SETUP mesofrac_installed)
add_test(NAME package_consumer_build
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/project
                 ${CMAKE_CURRENT_BINARY_DIR}/project-build --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
                 --test-command ${CMAKE_CURRENT_BINARY_DIR}/project-build/consumer)
set_tests_properties(package_consumer_build PROPERTIES LABELS package FIXTURES_REQUIRED mesofrac_installed)

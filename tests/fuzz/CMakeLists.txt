# Fuzzing the input reader and validator. The property (input_check): every text is accepted or
# refused with one printable line of input error; never another exception, a crash or a hang.
#  - fuzz_input_mutations (every build): corpus + seeded mutants; a short run in the default suite,
#    a long one (label `long`, with -DMESOFRAC_LONG_TESTS=ON).
#  - fuzz_input_libfuzzer (clang builds with -DMESOFRAC_LIBFUZZER=ON, see tools/fuzz.sh): the same
#    check under libFuzzer's coverage-guided search.
add_library(mesofrac_input_check STATIC input_check.cpp)
target_link_libraries(mesofrac_input_check PUBLIC mesofrac_app)
mesofrac_set_target_options(mesofrac_input_check)

add_executable(fuzz_input_mutations mutation_driver.cpp input_mutator.cpp)
target_link_libraries(fuzz_input_mutations PRIVATE mesofrac_input_check)
mesofrac_set_target_options(fuzz_input_mutations)

if(MESOFRAC_LIBFUZZER)
  add_executable(fuzz_input_libfuzzer libfuzzer_target.cpp)
  target_link_libraries(fuzz_input_libfuzzer PRIVATE mesofrac_input_check)
  target_link_options(fuzz_input_libfuzzer PRIVATE -fsanitize=fuzzer)
  mesofrac_set_target_options(fuzz_input_libfuzzer)
endif()

# The corpus: every shipped example, must-fail input and test input, with the files they name
# (study inputs name run inputs, points files, field libraries) beside them in the working directory.
set(fuzz_dir ${CMAKE_CURRENT_BINARY_DIR}/work)
set(corpus_dir ${fuzz_dir}/corpus)
file(MAKE_DIRECTORY ${corpus_dir})
file(GLOB corpus_files
     ${PROJECT_SOURCE_DIR}/examples/*.yaml ${PROJECT_SOURCE_DIR}/tests/fail/inputs/*.yaml ${PROJECT_SOURCE_DIR}/tests/app/*.yaml
     ${PROJECT_SOURCE_DIR}/tests/study/*.yaml ${PROJECT_SOURCE_DIR}/studies/*.yaml ${PROJECT_SOURCE_DIR}/studies/*/*.yaml
     ${PROJECT_SOURCE_DIR}/benchmarks/*.yaml)
foreach(f ${corpus_files})
  get_filename_component(name ${f} NAME)
  get_filename_component(parent ${f} DIRECTORY)
  get_filename_component(parent ${parent} NAME)
  configure_file(${f} ${corpus_dir}/${parent}_${name} COPYONLY)
  configure_file(${f} ${fuzz_dir}/${name} COPYONLY)
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/tests/app/points.csv ${fuzz_dir}/points.csv COPYONLY)

add_test(NAME fuzz_input_short
         COMMAND fuzz_input_mutations --executions 20000 --seed 1 --finding ${fuzz_dir}/finding_short.yaml ${corpus_dir}
         WORKING_DIRECTORY ${fuzz_dir})
set_tests_properties(fuzz_input_short PROPERTIES LABELS "fuzz;input")
if(MESOFRAC_LONG_TESTS)
  add_test(NAME fuzz_input_long
           COMMAND fuzz_input_mutations --executions 1000000 --seed 2 --finding ${fuzz_dir}/finding_long.yaml ${corpus_dir}
           WORKING_DIRECTORY ${fuzz_dir})
  set_tests_properties(fuzz_input_long PROPERTIES LABELS "fuzz;long" TIMEOUT 7200)
endif()

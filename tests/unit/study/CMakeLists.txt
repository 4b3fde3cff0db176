# Unit tests of mesofrac::study: the run summary's measures, the statistics, the summary file, the plan's order.
mesofrac_add_unit_test(study_summary test_run_summary.cpp LIBS mesofrac::study LABELS "unit;study")

# The shared queue the groups take their items from (study/src/shared_item_queue.hpp, internal), on 1-3 ranks.
add_executable(test_study_item_queue test_shared_item_queue.cpp ${PROJECT_SOURCE_DIR}/tests/unit/coupling/mpi_gtest_main.cpp)
target_link_libraries(test_study_item_queue PRIVATE mesofrac::study GTest::gtest MPI::MPI_CXX)
target_include_directories(test_study_item_queue PRIVATE "${PROJECT_SOURCE_DIR}/study/src")
mesofrac_set_target_options(test_study_item_queue)
set_target_properties(test_study_item_queue PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
foreach(np 1 2 3)
  mesofrac_add_mpi_test(study_item_queue_np${np} NP ${np} COMMAND $<TARGET_FILE:test_study_item_queue> LABELS "unit;study")
  set_tests_properties(study_item_queue_np${np} PROPERTIES TIMEOUT 120)
endforeach()

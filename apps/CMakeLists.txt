# The application library (jobs, input schema) is separate from main() so tests can link it.
add_library(mesofrac_app STATIC
  src/mpi_context.cpp
  src/input_file.cpp
  src/field_job.cpp
  src/mesh_job.cpp
  src/calibrate_job.cpp
  src/run_job.cpp
  src/study_job.cpp
  src/identify_job.cpp
  src/progress_log.cpp
  src/remaining_time.cpp
  src/output_files.cpp
  src/points_file.cpp
  src/scripts.cpp
  src/deferred_actions.cpp)
target_include_directories(mesofrac_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mesofrac_app PUBLIC mesofrac::identify mesofrac::study mesofrac::run mesofrac::coupling mesofrac::core mesofrac::stochastic mesofrac::input mesofrac::io MPI::MPI_CXX)
target_compile_definitions(mesofrac_app PRIVATE MESOFRAC_PYTHON="${Python3_EXECUTABLE}")
mesofrac_set_target_options(mesofrac_app)

add_executable(mesofrac src/main.cpp)
target_link_libraries(mesofrac PRIVATE mesofrac_app)
target_compile_definitions(mesofrac PRIVATE MESOFRAC_VERSION="${PROJECT_VERSION}")
mesofrac_set_target_options(mesofrac)
install(TARGETS mesofrac RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Plot scripts: copied into the build tree's share/ so the build tree works like an install.
set(MESOFRAC_SCRIPTS scripts/mesofrac_plot.py scripts/mesofrac_plot_study.py scripts/mesofrac_study_findings.py)
foreach(script ${MESOFRAC_SCRIPTS})
  configure_file(${script} ${MESOFRAC_BUILD_SHARE_DIR}/${script} COPYONLY)
endforeach()
install(FILES ${MESOFRAC_SCRIPTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/mesofrac/scripts)

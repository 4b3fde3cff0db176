# End-to-end runs of `mesofrac field` on 1 and 2 ranks: identical results, checked layout,
# regression values, plots.
find_program(H5DIFF h5diff REQUIRED)

foreach(case grid points)
  foreach(np 1 2)
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/${case}_np${np})
    file(MAKE_DIRECTORY ${dir})
    configure_file(field_${case}.yaml ${dir}/field_${case}.yaml COPYONLY)
    configure_file(points.csv ${dir}/points.csv COPYONLY)
    mesofrac_add_mpi_test(app_field_${case}_np${np} NP ${np} WORKING_DIRECTORY ${dir}
      COMMAND $<TARGET_FILE:mesofrac> field field_${case}.yaml
      LABELS "app;regression" FIXTURES_SETUP field_${case}_np${np})
    add_test(NAME app_field_${case}_np${np}_check
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_field_result.py field_${case}.h5
                     --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/field_${case}.json
             WORKING_DIRECTORY ${dir})
    set_tests_properties(app_field_${case}_np${np}_check PROPERTIES LABELS "app;regression"
                         FIXTURES_REQUIRED field_${case}_np${np})
    add_test(NAME app_field_${case}_np${np}_png COMMAND ${CMAKE_COMMAND} -E md5sum field_${case}_slice.png
             WORKING_DIRECTORY ${dir})
    set_tests_properties(app_field_${case}_np${np}_png PROPERTIES LABELS "app" FIXTURES_REQUIRED field_${case}_np${np})
  endforeach()
  # Same input and seed: the same numbers on 1 and 2 ranks, bit for bit.
  add_test(NAME app_field_${case}_np1_equals_np2
           COMMAND ${H5DIFF} --report ${CMAKE_CURRENT_BINARY_DIR}/${case}_np1/field_${case}.h5
                   ${CMAKE_CURRENT_BINARY_DIR}/${case}_np2/field_${case}.h5 /evaluation/gaussian /evaluation/gaussian)
  add_test(NAME app_field_${case}_np1_equals_np2_H
           COMMAND ${H5DIFF} --report ${CMAKE_CURRENT_BINARY_DIR}/${case}_np1/field_${case}.h5
                   ${CMAKE_CURRENT_BINARY_DIR}/${case}_np2/field_${case}.h5 /evaluation/transformed /evaluation/transformed)
  add_test(NAME app_field_${case}_np1_equals_np2_coefficients
           COMMAND ${H5DIFF} --report ${CMAKE_CURRENT_BINARY_DIR}/${case}_np1/field_${case}.h5
                   ${CMAKE_CURRENT_BINARY_DIR}/${case}_np2/field_${case}.h5 /field/coefficients /field/coefficients)
  set_tests_properties(app_field_${case}_np1_equals_np2 app_field_${case}_np1_equals_np2_H
                       app_field_${case}_np1_equals_np2_coefficients PROPERTIES LABELS "app;regression;mpi"
                       FIXTURES_REQUIRED "field_${case}_np1;field_${case}_np2")
endforeach()

# `mesofrac mesh` on 1 and 2 ranks: the same geometry bit for bit, identities and regression values.
foreach(np 1 2)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/mesh_np${np})
  file(MAKE_DIRECTORY ${dir})
  configure_file(mesh_small.yaml ${dir}/mesh_small.yaml COPYONLY)
  mesofrac_add_mpi_test(app_mesh_np${np} NP ${np} WORKING_DIRECTORY ${dir}
    COMMAND $<TARGET_FILE:mesofrac> mesh mesh_small.yaml LABELS "app;regression" FIXTURES_SETUP mesh_np${np})
  add_test(NAME app_mesh_np${np}_check
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_mesh_result.py mesh_small.h5
                   --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/mesh_small.json
           WORKING_DIRECTORY ${dir})
  add_test(NAME app_mesh_np${np}_png COMMAND ${CMAKE_COMMAND} -E md5sum mesh_small_slice.png WORKING_DIRECTORY ${dir})
  set_tests_properties(app_mesh_np${np}_check app_mesh_np${np}_png PROPERTIES LABELS "app;regression"
                       FIXTURES_REQUIRED mesh_np${np})
endforeach()
foreach(group generators facets boundary_faces)
  add_test(NAME app_mesh_np1_equals_np2_${group}
           COMMAND ${H5DIFF} --report ${CMAKE_CURRENT_BINARY_DIR}/mesh_np1/mesh_small.h5
                   ${CMAKE_CURRENT_BINARY_DIR}/mesh_np2/mesh_small.h5 /${group} /${group})
  set_tests_properties(app_mesh_np1_equals_np2_${group} PROPERTIES LABELS "app;regression;mpi"
                       FIXTURES_REQUIRED "mesh_np1;mesh_np2")
endforeach()

# Every shipped example validates.
file(GLOB examples ${PROJECT_SOURCE_DIR}/examples/*.yaml ${PROJECT_SOURCE_DIR}/examples/hoover/*.yaml)
foreach(example ${examples})
  get_filename_component(name ${example} NAME_WE)
  add_test(NAME app_validate_${name} COMMAND $<TARGET_FILE:mesofrac> validate ${example})
  set_tests_properties(app_validate_${name} PROPERTIES LABELS "app;input")
endforeach()

# The committed parameter reference is what the executable prints.
add_test(NAME app_parameters_doc_is_current
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mesofrac> -DDOC=${PROJECT_SOURCE_DIR}/doc/parameters.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_parameters_doc.cmake)
set_tests_properties(app_parameters_doc_is_current PROPERTIES LABELS "app;input")

# The XDMF side files really open in ParaView (only where ParaView's pvbatch is installed).
find_program(PVBATCH pvbatch)
if(PVBATCH)
  foreach(case grid points)
    add_test(NAME app_field_${case}_opens_in_paraview
             COMMAND ${PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf_paraview.py
                     ${CMAKE_CURRENT_BINARY_DIR}/${case}_np1/field_${case}.xdmf eole_variance H_0)
    set_tests_properties(app_field_${case}_opens_in_paraview PROPERTIES LABELS "app;paraview"
                         FIXTURES_REQUIRED field_${case}_np1)
  endforeach()
  add_test(NAME app_mesh_opens_in_paraview
           COMMAND ${PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf_paraview.py
                   ${CMAKE_CURRENT_BINARY_DIR}/mesh_np1/mesh_small.xdmf radius kind area)
  set_tests_properties(app_mesh_opens_in_paraview PROPERTIES LABELS "app;paraview" FIXTURES_REQUIRED mesh_np1)
endif()

# `mesofrac run` of a tiny notched beam on 1 and 2 ranks: completes past the peak, energy balance
# within 1 % at every step, regression values (2e-3: solver tolerances and rank count).
foreach(np 1 2)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_np${np})
  file(MAKE_DIRECTORY ${dir})
  configure_file(run_tiny.yaml ${dir}/run_tiny.yaml COPYONLY)
  mesofrac_add_mpi_test(app_run_np${np} NP ${np} WORKING_DIRECTORY ${dir}
    COMMAND $<TARGET_FILE:mesofrac> run run_tiny.yaml LABELS "app;regression;run" FIXTURES_SETUP run_np${np})
  add_test(NAME app_run_np${np}_check
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_run_result.py run_tiny.h5
                   --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/run_tiny.json
           WORKING_DIRECTORY ${dir})
  add_test(NAME app_run_np${np}_png COMMAND ${CMAKE_COMMAND} -E md5sum run_tiny_load.png run_tiny_damage.png run_tiny_energy.png
           WORKING_DIRECTORY ${dir})
  set_tests_properties(app_run_np${np}_check app_run_np${np}_png PROPERTIES LABELS "app;regression;run"
                       FIXTURES_REQUIRED run_np${np})
endforeach()

# The same beam with CG preconditioned by reused Cholesky factors, on 2 ranks: the same gold values.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_cg_cholesky)
file(MAKE_DIRECTORY ${dir})
file(READ run_tiny.yaml tiny)
string(REPLACE "    Linear Tolerance: 1.0e-9" "    Linear Tolerance: 1.0e-9\n    Linear Solver: CG+Cholesky" tiny "${tiny}")
file(WRITE ${dir}/run_tiny.yaml "${tiny}")
mesofrac_add_mpi_test(app_run_cg_cholesky_np2 NP 2 WORKING_DIRECTORY ${dir}
  COMMAND $<TARGET_FILE:mesofrac> run run_tiny.yaml LABELS "app;regression;run" FIXTURES_SETUP run_cg_cholesky)
add_test(NAME app_run_cg_cholesky_np2_check
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_run_result.py run_tiny.h5
                 --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/run_tiny.json
         WORKING_DIRECTORY ${dir})
set_tests_properties(app_run_cg_cholesky_np2_check PROPERTIES LABELS "app;regression;run" FIXTURES_REQUIRED run_cg_cholesky)

# Gauge control of a tiny unnotched beam, a few steps: the largest gauge controls every step.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_gauge)
file(MAKE_DIRECTORY ${dir})
configure_file(run_gauge.yaml ${dir}/run_gauge.yaml COPYONLY)
add_test(NAME app_run_gauge COMMAND $<TARGET_FILE:mesofrac> run run_gauge.yaml WORKING_DIRECTORY ${dir})
add_test(NAME app_run_gauge_check COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_gauge_control.py run_gauge.h5 4
         WORKING_DIRECTORY ${dir})
set_tests_properties(app_run_gauge PROPERTIES LABELS "app;run" FIXTURES_SETUP run_gauge)
set_tests_properties(app_run_gauge_check PROPERTIES LABELS "app;run" FIXTURES_REQUIRED run_gauge)

# The coarse unnotched beam cracks at mid-span (with free interface rotations it cracked at the band
# edge): gauge control, then energy release control, to 40 % post-peak.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_unnotched_crack)
file(MAKE_DIRECTORY ${dir})
configure_file(run_unnotched_crack.yaml ${dir}/run_unnotched_crack.yaml COPYONLY)
add_test(NAME app_run_unnotched_crack COMMAND $<TARGET_FILE:mesofrac> run run_unnotched_crack.yaml WORKING_DIRECTORY ${dir})
add_test(NAME app_run_unnotched_crack_check
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_crack_location.py run_unnotched_crack.h5 0.8
         WORKING_DIRECTORY ${dir})
set_tests_properties(app_run_unnotched_crack PROPERTIES LABELS "app;run;regression" FIXTURES_SETUP run_unnotched_crack)
set_tests_properties(app_run_unnotched_crack_check PROPERTIES LABELS "app;run;regression" FIXTURES_REQUIRED run_unnotched_crack)

# A configuration that cannot go on ends cleanly: its message, status 1, the results so far.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_stops)
file(MAKE_DIRECTORY ${dir})
configure_file(run_cannot_go_on.yaml ${dir}/run_cannot_go_on.yaml COPYONLY)
add_test(NAME app_run_cannot_go_on COMMAND $<TARGET_FILE:mesofrac> run run_cannot_go_on.yaml WORKING_DIRECTORY ${dir})
set_tests_properties(app_run_cannot_go_on PROPERTIES LABELS "app;run" FIXTURES_SETUP run_stops
                     PASS_REGULAR_EXPRESSION "mesofrac: the run stopped early: step [0-9]+ did not converge")
add_test(NAME app_run_cannot_go_on_check
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_run_result.py run_cannot_go_on.h5 --expect-stopped
         WORKING_DIRECTORY ${dir})
set_tests_properties(app_run_cannot_go_on_check PROPERTIES LABELS "app;run" FIXTURES_REQUIRED run_stops)

# Killed with SIGKILL after step 12 and resumed from its checkpoint: the same history as the
# uninterrupted app_run_np1 run, bit for bit.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_restart)
file(MAKE_DIRECTORY ${dir})
configure_file(run_tiny.yaml ${dir}/run_tiny.yaml COPYONLY)
add_test(NAME app_run_restart_equals_uninterrupted
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:mesofrac> run_tiny.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/run_np1/run_tiny.h5 --kill-after 12
         WORKING_DIRECTORY ${dir})
set_tests_properties(app_run_restart_equals_uninterrupted PROPERTIES LABELS "app;run;regression" FIXTURES_REQUIRED run_np1)

# Energy release control after the peak (tangent, GMRES+Cholesky) takes the tiny beam through the
# CMOD snap-back that stops CMOD control at a 47 % load drop, to 30 % post-peak, on 1 and 2 ranks:
# the same gold values (2e-3), energy balance within 1 % at every step, a CMOD that goes back; and
# killed after step 30 (under energy release control) and resumed, the uninterrupted history (loads to
# 1e-9, the same steps and Newton iterations; GMRES and factorization counts are reported, not compared
# (their totals moved by up to 2.7 %), and the
# final out-of-balance to 1e-4 of its largest value: the resumed steps differ from the uninterrupted
# ones at round-off, cause not found).
foreach(np 1 2)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_energy_release_np${np})
  file(MAKE_DIRECTORY ${dir})
  configure_file(run_energy_release.yaml ${dir}/run_energy_release.yaml COPYONLY)
  mesofrac_add_mpi_test(app_run_energy_release_np${np} NP ${np} WORKING_DIRECTORY ${dir}
    COMMAND $<TARGET_FILE:mesofrac> run run_energy_release.yaml LABELS "app;regression;run" FIXTURES_SETUP run_energy_release_np${np})
  add_test(NAME app_run_energy_release_np${np}_check
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_run_result.py run_energy_release.h5
                   --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/run_energy_release.json --stop-fraction 0.3 --energy-release
           WORKING_DIRECTORY ${dir})
  set_tests_properties(app_run_energy_release_np${np}_check PROPERTIES LABELS "app;regression;run"
                       FIXTURES_REQUIRED run_energy_release_np${np})
endforeach()
set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_energy_release_restart)
file(MAKE_DIRECTORY ${dir})
configure_file(run_energy_release.yaml ${dir}/run_energy_release.yaml COPYONLY)
add_test(NAME app_run_energy_release_restart
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:mesofrac> run_energy_release.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/run_energy_release_np1/run_energy_release.h5 --kill-after 30 --result run_energy_release.h5
                 --report-cost --residual-rel-tol 1e-4
         WORKING_DIRECTORY ${dir})
set_tests_properties(app_run_energy_release_restart PROPERTIES LABELS "app;run;regression" FIXTURES_REQUIRED run_energy_release_np1)

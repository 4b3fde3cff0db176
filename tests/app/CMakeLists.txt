# End-to-end runs of the mesofrac jobs (field, mesh, run) on 1 and 2 ranks, each in its own build
# directory: identical results across rank counts, checked layouts, regression values, plots, restart.
find_program(H5DIFF h5diff REQUIRED)

# mesofrac_add_job_test(NAME JOB job INPUT file [NP n] [FILES ...] [CHECK script args...] [LABELS ...])
# Runs `mesofrac JOB INPUT` (through mpirun on NP ranks when NP is given) in its own build directory
# NAME, with INPUT and FILES (paths relative to this directory, or absolute) copied there, as test
# app_NAME, which sets up the fixture NAME; CHECK, a Python script of this directory with its
# arguments, checks the result there as app_NAME_check.
function(mesofrac_add_job_test name)
  cmake_parse_arguments(ARG "" "JOB;INPUT;NP;EXPECT" "FILES;CHECK;LABELS" ${ARGN})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${dir})
  foreach(f ${ARG_INPUT} ${ARG_FILES})
    get_filename_component(base ${f} NAME)
    configure_file(${f} ${dir}/${base} COPYONLY)
  endforeach()
  get_filename_component(input ${ARG_INPUT} NAME)
  set(labels "app;${ARG_LABELS}")
  if(ARG_NP)
    mesofrac_add_mpi_test(app_${name} NP ${ARG_NP} WORKING_DIRECTORY ${dir} COMMAND $<TARGET_FILE:mesofrac> ${ARG_JOB} ${input}
                          LABELS "${labels}" FIXTURES_SETUP ${name})
  else()
    add_test(NAME app_${name} COMMAND $<TARGET_FILE:mesofrac> ${ARG_JOB} ${input} WORKING_DIRECTORY ${dir})
    set_tests_properties(app_${name} PROPERTIES LABELS "${labels}" FIXTURES_SETUP ${name})
  endif()
  if(ARG_EXPECT)  # the run passes when its output matches this regular expression (whatever its exit code)
    set_tests_properties(app_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${ARG_EXPECT}")
  endif()
  if(ARG_CHECK)
    list(POP_FRONT ARG_CHECK script)
    add_test(NAME app_${name}_check COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARG_CHECK}
             WORKING_DIRECTORY ${dir})
    set_tests_properties(app_${name}_check PROPERTIES LABELS "${labels}" FIXTURES_REQUIRED ${name})
  endif()
endfunction()

# mesofrac_replaced_input(OUT NAME SOURCE LINE REPLACEMENT): writes generated/NAME/<SOURCE's name>, a copy
# of SOURCE with the line LINE (which must be there) replaced by REPLACEMENT (which may hold several lines),
# and sets OUT to it.
function(mesofrac_replaced_input out name source line replacement)
  file(READ ${source} text)
  string(FIND "${text}" "${line}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "mesofrac: '${line}' is not a line of ${source}")
  endif()
  string(REPLACE "${line}\n" "${replacement}\n" text "${text}")
  get_filename_component(base ${source} NAME)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/generated/${name}/${base})
  file(WRITE ${file} "${text}")
  set(${out} ${file} PARENT_SCOPE)
endfunction()

# mesofrac_variant_input(OUT NAME SOURCE AFTER ADDED): the same with the line ADDED inserted after the line
# AFTER (which must be there).
function(mesofrac_variant_input out name source after added)
  mesofrac_replaced_input(file ${name} ${source} "${after}" "${after}\n${added}")
  set(${out} ${file} PARENT_SCOPE)
endfunction()

# mesofrac_add_tiny_script_test(NAME DIR SCRIPT INPUT input [ARGS ...] LABELS ... [PROPERTIES ...]): a checking
# script of this directory run in DIR (under the build tree) as `SCRIPT mesofrac run_tiny.yaml ARGS`,
# with `input` copied there as run_tiny.yaml.
function(mesofrac_add_tiny_script_test name dir script)
  cmake_parse_arguments(ARG "" "INPUT" "ARGS;LABELS;PROPERTIES" ${ARGN})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${dir})
  file(MAKE_DIRECTORY ${work})
  configure_file(${ARG_INPUT} ${work}/run_tiny.yaml COPYONLY)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:mesofrac> run_tiny.yaml ${ARG_ARGS}
           WORKING_DIRECTORY ${work})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" ${ARG_PROPERTIES})
endfunction()

# The checksums of a job's PNGs (the plot script ran and wrote them), as test app_NAME_png.
function(mesofrac_add_png_test name)
  add_test(NAME app_${name}_png COMMAND ${CMAKE_COMMAND} -E md5sum ${ARGN} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(app_${name}_png PROPERTIES LABELS "app;regression" FIXTURES_REQUIRED ${name})
endfunction()

# h5diff of one group of two jobs' results, as test NAME: the same numbers bit for bit.
function(mesofrac_add_h5diff_test name first second result group)
  add_test(NAME ${name} COMMAND ${H5DIFF} --report ${CMAKE_CURRENT_BINARY_DIR}/${first}/${result}
                                ${CMAKE_CURRENT_BINARY_DIR}/${second}/${result} ${group} ${group})
  set_tests_properties(${name} PROPERTIES LABELS "app;regression;mpi" FIXTURES_REQUIRED "${first};${second}")
endfunction()

foreach(case grid points)
  foreach(np 1 2 3)
    mesofrac_add_job_test(field_${case}_np${np} JOB field INPUT field_${case}.yaml NP ${np} FILES points.csv LABELS regression
                          CHECK check_field_result.py field_${case}.h5 --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/field_${case}.json)
    mesofrac_add_png_test(field_${case}_np${np} field_${case}_slice.png)
  endforeach()
  # Same input and seed: the same numbers on 1 and 2 ranks, bit for bit.
  foreach(group gaussian:/evaluation/gaussian H:/evaluation/transformed coefficients:/field/coefficients)
    string(REPLACE ":" ";" group ${group})
    list(GET group 0 suffix)
    list(GET group 1 path)
    if(suffix STREQUAL "gaussian")
      set(test app_field_${case}_np1_equals_np2)
    else()
      set(test app_field_${case}_np1_equals_np2_${suffix})
    endif()
    mesofrac_add_h5diff_test(${test} field_${case}_np1 field_${case}_np2 field_${case}.h5 ${path})
    mesofrac_add_h5diff_test(${test}_np3 field_${case}_np1 field_${case}_np3 field_${case}.h5 ${path})
  endforeach()
endforeach()

# `mesofrac mesh` on 1 and 2 ranks: the same geometry bit for bit, identities and regression values.
foreach(np 1 2)
  mesofrac_add_job_test(mesh_np${np} JOB mesh INPUT mesh_small.yaml NP ${np} LABELS regression
                        CHECK check_mesh_result.py mesh_small.h5 --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/mesh_small.json)
  mesofrac_add_png_test(mesh_np${np} mesh_small_slice.png)
endforeach()
foreach(group generators facets boundary_faces)
  mesofrac_add_h5diff_test(app_mesh_np1_equals_np2_${group} mesh_np1 mesh_np2 mesh_small.h5 /${group})
endforeach()

# Every shipped example and benchmark input validates.
file(GLOB examples ${PROJECT_SOURCE_DIR}/examples/*.yaml ${PROJECT_SOURCE_DIR}/examples/hoover/*.yaml
     ${PROJECT_SOURCE_DIR}/benchmarks/*.yaml)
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
                     ${CMAKE_CURRENT_BINARY_DIR}/field_${case}_np1/field_${case}.xdmf eole_variance H_0)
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
  mesofrac_add_job_test(run_np${np} JOB run INPUT run_tiny.yaml NP ${np} LABELS "regression;run"
                        CHECK check_run_result.py run_tiny.h5 --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/run_tiny.json)
  mesofrac_add_png_test(run_np${np} run_tiny_load.png run_tiny_damage.png run_tiny_energy.png)
endforeach()
# With the Cholesky factors (the default CG+Cholesky) the 2- and 3-rank runs are the 1-rank run bit
# for bit: the matrix rows, internal forces and energies are summed in element order whatever the
# partition. (3 ranks on the 2 cores: --oversubscribe.)
mesofrac_add_job_test(run_np3 JOB run INPUT run_tiny.yaml NP 3 LABELS "run;mpi")
foreach(np 2 3)
  add_test(NAME app_run_np${np}_equals_np1
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_same_history.py
                   ${CMAKE_CURRENT_BINARY_DIR}/run_np${np}/run_tiny.h5 ${CMAKE_CURRENT_BINARY_DIR}/run_np1/run_tiny.h5 --rel-tol 0)
  set_tests_properties(app_run_np${np}_equals_np1 PROPERTIES LABELS "app;run;regression;mpi" FIXTURES_REQUIRED "run_np1;run_np${np}")
endforeach()

# The iterative solvers (MueLu, Ifpack2: their preconditioners depend on the partition) on 1, 2 and 3
# ranks (label long): histories within 1e-4 of each column's largest value, the last damage within
# 1e-3; Newton and Krylov counts may differ. Measured 2026-12-22 against 1 rank: load at most 5.9e-6,
# dissipated energy 1.3e-6, damage 2.7e-5 (2 and 3 ranks, both solvers; doc/reliability.md).
if(MESOFRAC_LONG_TESTS)
  foreach(solver MueLu Ifpack2)
    mesofrac_variant_input(input iterative_${solver} run_tiny.yaml "    Linear Tolerance: 1.0e-9" "    Linear Solver: CG+${solver}")
    foreach(np 1 2 3)
      mesofrac_add_job_test(run_${solver}_np${np} JOB run INPUT ${input} NP ${np} LABELS "run;mpi;long")
    endforeach()
    foreach(np 2 3)
      add_test(NAME app_run_${solver}_np${np}_near_np1
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_same_history.py
                       ${CMAKE_CURRENT_BINARY_DIR}/run_${solver}_np${np}/run_tiny.h5 ${CMAKE_CURRENT_BINARY_DIR}/run_${solver}_np1/run_tiny.h5
                       --rel-tol 1e-4 --residual-rel-tol 1e3 --report-cost --report-newton --damage-tol 1e-3)
      set_tests_properties(app_run_${solver}_np${np}_near_np1 PROPERTIES LABELS "app;run;mpi;long"
                           FIXTURES_REQUIRED "run_${solver}_np1;run_${solver}_np${np}")
    endforeach()
  endforeach()
endif()

# The same beam with CG preconditioned by reused Cholesky factors, on 2 ranks: the same gold values.
mesofrac_variant_input(input cg_cholesky run_tiny.yaml "    Linear Tolerance: 1.0e-9" "    Linear Solver: CG+Cholesky")
mesofrac_add_job_test(run_cg_cholesky_np2 JOB run INPUT ${input} NP 2 LABELS "regression;run"
                      CHECK check_run_result.py run_tiny.h5 --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/run_tiny.json)

# Gauge control of a tiny unnotched beam, a few steps: the largest gauge controls every step.
mesofrac_add_job_test(run_gauge JOB run INPUT run_gauge.yaml LABELS run CHECK check_gauge_control.py run_gauge.h5 4)

# The coarse unnotched beam cracks at mid-span (with free interface rotations it cracked at the band
# edge): gauge control, then energy release control, to 40 % post-peak.
mesofrac_add_job_test(run_unnotched_crack JOB run INPUT run_unnotched_crack.yaml LABELS "run;regression"
                      CHECK check_crack_location.py run_unnotched_crack.h5 0.8)

# A lean model against the full one on the same grains (Meso-Structure/Placement Band Width): the tiny
# notched beam, the lean band 30 mm of the full 50 mm, also on 2 ranks (the same history bit for bit: the
# Krylov solves run on rank 0). Measured 2026-12-20: peak +4.8 %, area under load-CMOD +17 %, dissipated
# energy +1.7 %, crack position 0.27 mm apart. The area is far off because these coarse grains (6-10 mm)
# make a band softer than the FE region, whose modulus is that of the EVSB grains; on Hoover Da and Ca
# (2-10 mm) the lean bands were within 1 % (doc/validation.md, "A lean band"). The tolerances say that, with
# room for other machines. No unnotched case: on the unnotched tiny beam a 30 mm band moved the crack (8 mm
# against -5 mm) and a 40 mm one stopped after its peak (doc/validation.md).
mesofrac_add_job_test(run_lean_notched_full JOB run INPUT run_lean_notched.yaml LABELS "run;regression")
foreach(np 1 2)
  mesofrac_replaced_input(input lean_notched_np${np} run_lean_notched.yaml "    Seed: 4" "    Seed: 4\n    Placement Band Width: 0.05")
  mesofrac_replaced_input(input lean_notched_np${np} ${input} "    Band Width: 0.05" "    Band Width: 0.03")
  mesofrac_add_job_test(run_lean_notched_np${np} JOB run INPUT ${input} NP ${np} LABELS "run;regression")
endforeach()
add_test(NAME app_run_lean_notched_vs_full
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_lean_vs_full.py
                 ${CMAKE_CURRENT_BINARY_DIR}/run_lean_notched_np1/run_lean_notched.h5
                 ${CMAKE_CURRENT_BINARY_DIR}/run_lean_notched_full/run_lean_notched.h5
                 --peak 0.07 --area 0.22 --energy 0.04 --crack 0.002)
set_tests_properties(app_run_lean_notched_vs_full PROPERTIES LABELS "app;run;regression"
                     FIXTURES_REQUIRED "run_lean_notched_full;run_lean_notched_np1")
add_test(NAME app_run_lean_notched_np2_equals_np1
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_same_history.py
                 ${CMAKE_CURRENT_BINARY_DIR}/run_lean_notched_np2/run_lean_notched.h5
                 ${CMAKE_CURRENT_BINARY_DIR}/run_lean_notched_np1/run_lean_notched.h5 --rel-tol 0)
set_tests_properties(app_run_lean_notched_np2_equals_np1 PROPERTIES LABELS "app;run;regression;mpi"
                     FIXTURES_REQUIRED "run_lean_notched_np1;run_lean_notched_np2")

# A 26 mm band (its edge at 70 % of the mid-span moment): with the interface contacts elastic the
# crack forms at mid-span and none of them holds it; with them damaging (the default) it grows along
# the band edge (79 % of the energy within 10 mm of mid-span), and the run's band-edge check says so.
mesofrac_add_job_test(run_unnotched_narrow_band JOB run INPUT run_unnotched_narrow_band.yaml LABELS "run;regression"
                      CHECK check_crack_location.py run_unnotched_narrow_band.h5 0.95 --no-held)
mesofrac_add_job_test(run_band_edge_warning JOB run INPUT run_band_edge_warning.yaml LABELS "run;regression"
                      CHECK check_band_edge_share.py run_band_edge_warning.h5 0.3
                      EXPECT "past the peak from step [0-9]+ on: not the fracture of the beam")
add_test(NAME app_run_band_edge_restart_refused
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart_refused.py $<TARGET_FILE:mesofrac>
                 run_band_edge_warning.checkpoint.h5 run_band_edge_warning.h5
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/run_band_edge_warning)
set_tests_properties(app_run_band_edge_restart_refused PROPERTIES LABELS "app;run" FIXTURES_REQUIRED run_band_edge_warning)

mesofrac_add_job_test(run_held_crack JOB run INPUT run_held_crack.yaml LABELS run
                      EXPECT "at step [0-9]+ the interface contacts, kept elastic .* would have dissipated [0-9]+ % of the energy")

# Solver/Unloading Checks take the tiny beam's load-controlled energy release run with backtracking
# past the 47 % load drop where every attempt cycled (it stops there without them, at step 47) to 30 %
# post-peak: steps 40 and 42 (683 N) pass by the stall rescue with unloading checks. 170 Newton
# iterations in the accepted steps; with the secant mask left set after a checked direction (the
# next tangents wrong for those contacts) 438.
mesofrac_add_job_test(run_unloading_checks JOB run INPUT run_unloading_checks.yaml LABELS "run;regression"
                      CHECK check_run_result.py run_unloading_checks.h5 --stop-fraction 0.3 --energy-release
                            --max-newton-iterations 200
                      EXPECT "stall rescue with unloading checks")

# A beam with two local mechanisms (singular 6x6 blocks held by springs) passes its self-weight
# step: the springs take their particles' weight along the mechanism.
mesofrac_add_job_test(run_mechanism_self_weight JOB run INPUT run_mechanism_self_weight.yaml LABELS run
                      EXPECT "2 node\\(s\\) with a local mechanism.*completed: Loading/Maximum Steps reached")

# A configuration that cannot go on ends cleanly: its message, status 1, the results so far.
mesofrac_add_job_test(run_cannot_go_on JOB run INPUT run_cannot_go_on.yaml LABELS run
                      CHECK check_run_result.py run_cannot_go_on.h5 --expect-stopped
                      EXPECT "mesofrac: the run stopped early: step [0-9]+ did not converge")

# A step refused by the damage limit at the minimum increment (a limit of 0.05, no cut-back room): by
# default taken as it converged, with a message, and the run goes on to its end; with
# `Accept Damage At Minimum Increment: false` the run ends there (exit 1).
mesofrac_replaced_input(damage_limit_input run_damage_at_minimum run_tiny.yaml "    Linear Tolerance: 1.0e-9"
                        "    Linear Tolerance: 1.0e-9\n    Maximum Damage Increment: 0.05")
mesofrac_replaced_input(damage_limit_input run_damage_at_minimum ${damage_limit_input} "    Stop Fraction: 0.7"
                        "    Stop Fraction: 0.7\n    Minimum Increment: 2.0e-6\n    Maximum Steps: 12")
mesofrac_add_job_test(run_damage_at_minimum JOB run INPUT ${damage_limit_input} LABELS run
                      EXPECT "taken at the minimum increment with a contact's damage growing by")
mesofrac_replaced_input(damage_stop_input run_damage_at_minimum_stop ${damage_limit_input} "    Maximum Damage Increment: 0.05"
                        "    Maximum Damage Increment: 0.05\n    Accept Damage At Minimum Increment: false")
mesofrac_add_job_test(run_damage_at_minimum_stop JOB run INPUT ${damage_stop_input} LABELS run
                      EXPECT "did not converge with .*a contact's damage grew by")

# The tangent's progress check is for a step's first attempt only: with `Tangent Check Iteration: 1`
# every first attempt that does not converge in one Newton iteration is given up and cut back, and
# the attempts after the cut-back run without the check, so the lean beam still reaches 50 %
# post-peak (with the check on every attempt it stopped at step 15 at the minimum increment).
mesofrac_replaced_input(progress_check_input run_progress_check_first_attempt run_lean_notched.yaml
                        "    Linear Maximum Iterations: 100" "    Linear Maximum Iterations: 100\n    Tangent Check Iteration: 1")
mesofrac_add_job_test(run_progress_check_first_attempt JOB run INPUT ${progress_check_input} LABELS run
                      EXPECT "completed: the load fell below 50 % of its maximum")

# A step that still stalls at the minimum increment: the lean beam with a tolerance of 2e-6 and no room to cut
# back (Minimum Increment 1e-6) stops at step 19, its best iterate at 3.1 times the tolerance; with `Accept
# Stall At Minimum Increment: 5` that step is taken at its best iterate, with a message, and the run goes on.
mesofrac_replaced_input(stall_input run_stall_at_minimum run_lean_notched.yaml "    Linear Maximum Iterations: 100"
                        "    Linear Maximum Iterations: 100\n    Tolerance: 2.0e-6")
mesofrac_replaced_input(stall_input run_stall_at_minimum ${stall_input} "    Maximum Increment: 1.0e-5"
                        "    Maximum Increment: 1.0e-5\n    Minimum Increment: 1.0e-6")
mesofrac_add_job_test(run_stall_at_minimum_stops JOB run INPUT ${stall_input} LABELS run
                      EXPECT "stopped: step 19 did not converge with dissipation increments down to the minimum")
mesofrac_replaced_input(accepted_input run_stall_at_minimum_accepted ${stall_input} "    Tolerance: 2.0e-6"
                        "    Tolerance: 2.0e-6\n    Accept Stall At Minimum Increment: 5")
mesofrac_add_job_test(run_stall_at_minimum_accepted JOB run INPUT ${accepted_input} LABELS run
                      EXPECT "step 19 taken at the minimum increment at its best iterate")
# With `Loading/Control Fallback: true` the step that stalls under energy release control at the minimum
# is taken under CMOD control instead, energy release control starts again after it, and the run
# reaches 50 % post-peak with the energy balance kept at every step.
mesofrac_replaced_input(fallback_input run_control_fallback ${stall_input} "    Minimum Increment: 1.0e-6"
                        "    Minimum Increment: 1.0e-6\n    Control Fallback: true")
mesofrac_add_job_test(run_control_fallback JOB run INPUT ${fallback_input} LABELS run
                      CHECK check_run_result.py run_lean_notched.h5 --stop-fraction 0.5 --energy-release --control-fallback 1
                      EXPECT "step 19 taken under CMOD control .*completed: the load fell below 50 % of its maximum")

# Killed with SIGKILL after step 12 and resumed from its checkpoint (written after every step):
# the history of the uninterrupted app_run_np1 run, bit for bit.
mesofrac_variant_input(checkpointed_tiny restart run_tiny.yaml "    State Interval: 5" "    Checkpoint Interval: 1")
mesofrac_add_tiny_script_test(app_run_restart_equals_uninterrupted run_restart check_restart.py INPUT ${checkpointed_tiny}
                              ARGS ${CMAKE_CURRENT_BINARY_DIR}/run_np1/run_tiny.h5 --kill-after 12
                              LABELS "app;run;regression" PROPERTIES FIXTURES_REQUIRED run_np1)

# Kill anywhere: killed with SIGKILL eight times (at random moments, inside checkpoint writes, inside
# the result write) and resumed each time: the uninterrupted app_run_np1 run bit for bit, and no kill
# leaves a torn or stale file. The long form (label long) kills 40 times.
mesofrac_add_tiny_script_test(app_run_kill_anywhere run_kill_anywhere check_kill_anywhere.py INPUT ${checkpointed_tiny}
                              ARGS ${CMAKE_CURRENT_BINARY_DIR}/run_np1/run_tiny.h5 --kills 8 --seed 1
                              LABELS "app;run;reliability" PROPERTIES FIXTURES_REQUIRED run_np1)
# Full disks (a tmpfs mounted by the test: root, else skipped): a field library, a checkpoint and a
# result that cannot be written give one line naming the file and exit status 1, leave no temporary
# file and the earlier file untouched; the run continues from its kept checkpoint once there is room.
mesofrac_add_tiny_script_test(app_disk_full disk_full check_disk_full.py INPUT ${checkpointed_tiny}
                              ARGS ${CMAKE_CURRENT_BINARY_DIR}/run_np1/run_tiny.h5 ${CMAKE_CURRENT_SOURCE_DIR}/field_grid.yaml
                              LABELS "app;run;reliability" PROPERTIES FIXTURES_REQUIRED run_np1 SKIP_RETURN_CODE 77)

# Damaged and foreign files: checkpoints and field libraries truncated at random places, with single
# bytes flipped (each refused, or harmless with what is read unchanged), of another kind, of a newer
# format, of another model: exit status 2, one line naming the file, nothing written.
mesofrac_add_tiny_script_test(app_bad_files bad_files check_bad_files.py INPUT ${checkpointed_tiny}
                              ARGS ${PROJECT_SOURCE_DIR}/tests/study LABELS "app;run;reliability")

if(MESOFRAC_LONG_TESTS)
  # Memory of a run of several hundred steps (benchmarks/memory_growth.py): the resident set does not
  # grow over the second half beyond 16 KiB per step (the history rows are a few hundred bytes).
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_memory_growth)
  file(MAKE_DIRECTORY ${dir})
  configure_file(${PROJECT_SOURCE_DIR}/benchmarks/memory_growth_tiny.yaml ${dir}/memory_growth_tiny.yaml COPYONLY)
  add_test(NAME app_run_memory_growth
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/benchmarks/memory_growth.py $<TARGET_FILE:mesofrac>
                   memory_growth_tiny.yaml --max-growth 16
           WORKING_DIRECTORY ${dir})
  set_tests_properties(app_run_memory_growth PROPERTIES LABELS "app;run;reliability;long" TIMEOUT 3600)

  mesofrac_add_tiny_script_test(app_run_kill_anywhere_long run_kill_anywhere_long check_kill_anywhere.py INPUT ${checkpointed_tiny}
                                ARGS ${CMAKE_CURRENT_BINARY_DIR}/run_np1/run_tiny.h5 --kills 40 --seed 2 --max-occurrence 1
                                LABELS "app;run;reliability;long" PROPERTIES FIXTURES_REQUIRED run_np1 TIMEOUT 3600)
endif()

# Energy release control after the peak (tangent, GMRES+Cholesky) takes the tiny beam (slaved
# rotations) through its CMOD snap-back to 30 % post-peak on 1 rank: gold values (2e-3), energy
# balance within 1 % at every step, a CMOD that goes back.
# On 2 ranks the first 40 steps (energy release from step 12, the snap-back from step 32) equal the
# 1-rank run's bit for bit, GMRES and factorization counts included (before the rows, forces and
# energies were summed in element order and GMRES ran on rank 0's copy, they differed by 2.0e-9).
# Killed with SIGKILL after step 30 (under energy release control) and resumed to step 45: the
# uninterrupted history's first 45 steps bit for bit, GMRES and factorization counts included.
# (The 2-rank and restart runs are shorter to keep the default suite near 20 minutes.)
mesofrac_add_job_test(run_energy_release_np1 JOB run INPUT run_energy_release.yaml NP 1 LABELS "regression;run"
                      CHECK check_run_result.py run_energy_release.h5 --gold ${CMAKE_CURRENT_SOURCE_DIR}/gold/run_energy_release.json
                            --stop-fraction 0.3 --energy-release)
mesofrac_variant_input(input energy_release_40 run_energy_release.yaml "    Dissipation Control: After Peak" "    Maximum Steps: 40")
mesofrac_add_job_test(run_energy_release_np2 JOB run INPUT ${input} NP 2 LABELS "regression;run;mpi"
                      CHECK check_same_history.py run_energy_release.h5
                            ${CMAKE_CURRENT_BINARY_DIR}/run_energy_release_np1/run_energy_release.h5 --prefix --rel-tol 0)
set_tests_properties(app_run_energy_release_np2_check PROPERTIES FIXTURES_REQUIRED "run_energy_release_np1;run_energy_release_np2")
set(dir ${CMAKE_CURRENT_BINARY_DIR}/run_energy_release_restart)
file(MAKE_DIRECTORY ${dir})
mesofrac_variant_input(input energy_release_45 run_energy_release.yaml "    Dissipation Control: After Peak" "    Maximum Steps: 45")
configure_file(${input} ${dir}/run_energy_release.yaml COPYONLY)
add_test(NAME app_run_energy_release_restart
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:mesofrac> run_energy_release.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/run_energy_release_np1/run_energy_release.h5 --kill-after 30 --result run_energy_release.h5
                 --prefix
         WORKING_DIRECTORY ${dir})
set_tests_properties(app_run_energy_release_restart PROPERTIES LABELS "app;run;regression" FIXTURES_REQUIRED run_energy_release_np1)
# The same with backtracking and Solver/Stall Acceptance Factor 10: at step 24 (961 N, 25 % past the
# peak) the Newton iteration of a tiny dissipation increment found an unloaded state down the secant
# (215 N), which satisfies the energy release constraint as well, and the run 'completed'.
# Loading/Energy Release Load Change refuses such steps: the run stops there with its message, and no
# kept step changes the load by half.
mesofrac_variant_input(input energy_release_backtrack run_energy_release.yaml "    Stiffness: Tangent"
                       "    Line Search: Backtrack\n    Stall Acceptance Factor: 10.0")
mesofrac_add_job_test(run_energy_release_backtrack JOB run INPUT ${input} LABELS run
                      CHECK check_run_result.py run_energy_release.h5 --expect-stopped --energy-release
                      EXPECT "the run stopped early: step [0-9]+ did not converge with dissipation increments down to the minimum")

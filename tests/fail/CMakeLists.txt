# Must-fail inputs: each gives exit status 2, one message naming the key, and no output file.
set(fail_dir ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${fail_dir})
file(WRITE ${fail_dir}/.keep "")
# mesofrac_add_fail_test(NAME EXPECT [COMMAND field|mesh]): inputs/NAME.yaml run with that command.
function(mesofrac_add_fail_test name expect)
  cmake_parse_arguments(ARG "" "COMMAND" "" ${ARGN})
  if(NOT ARG_COMMAND)
    set(ARG_COMMAND field)
  endif()
  configure_file(inputs/${name}.yaml ${fail_dir}/${name}.yaml COPYONLY)
  add_test(NAME fail_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:mesofrac>|${ARG_COMMAND}|${name}.yaml" "-DEXPECT=${expect}"
                   -DOUTPUT=out.h5 -DWORKDIR=${fail_dir} -P ${PROJECT_SOURCE_DIR}/cmake/run_expect_failure.cmake)
  set_tests_properties(fail_${name} PROPERTIES LABELS "fail;input" RESOURCE_LOCK fail_workdir)
endfunction()

mesofrac_add_fail_test(negative_correlation_length
  "at 'mesofrac/Field/Correlation Lengths': got \\[-0.04, 0.04, 0.04\\]; must be a list of 3 numbers, each > 0")
mesofrac_add_fail_test(trace_fraction_zero "at 'mesofrac/Field/Trace Fraction': got 0; must be a number in \\(0, 1\\]")
mesofrac_add_fail_test(trace_fraction_above_one "at 'mesofrac/Field/Trace Fraction': got 1.5; must be a number in \\(0, 1\\]")
mesofrac_add_fail_test(cov_zero "at 'mesofrac/Field/Marginal/Gaussian Standard Deviation': got 0; must be a number > 0")
mesofrac_add_fail_test(cov_negative "at 'mesofrac/Field/Marginal/Gaussian Standard Deviation': got -0.25; must be a number > 0")
mesofrac_add_fail_test(missing_node_counts "at 'mesofrac/Field/Grid/Node Counts': got nothing \\(the key is missing\\); this key is required")
mesofrac_add_fail_test(unknown_key "at 'mesofrac/Field/Corelation Lengths': got an unknown key; allowed keys here: 'Correlation Lengths'")
mesofrac_add_fail_test(wrong_type "at 'mesofrac/Realizations/Count': got 'many'; must be an integer")
mesofrac_add_fail_test(bad_sampling "at 'mesofrac/Realizations/Sampling': got 'LHS'; must be one of: 'LHS-mean'")
mesofrac_add_fail_test(realization_out_of_range "at 'mesofrac/Evaluation/Realizations': got 8; each index must be below")
mesofrac_add_fail_test(no_graft "at 'mesofrac/Field/Marginal': got these parameters; grafted Gauss-Weibull: no Gaussian core")
mesofrac_add_fail_test(missing_points_file "at 'mesofrac/Evaluation/Points File': got 'no_such_points.csv'; the file does not exist")
mesofrac_add_fail_test(output_directory_missing "at 'mesofrac/Output/File': got 'no_such_directory/out.h5'; the directory")
mesofrac_add_fail_test(wrong_root "the top-level key must be 'mesofrac:'")
mesofrac_add_fail_test(yaml_syntax "cannot read 'yaml_syntax.yaml' as YAML: Parser failure at line 4 column 1: Expected one of")
mesofrac_add_fail_test(top_level_key_beside_root
  "cannot read 'top_level_key_beside_root.yaml' as YAML: Parser failure at line 16 column 1: more than one top-level block")
mesofrac_add_fail_test(top_level_value_beside_root
  "cannot read 'top_level_value_beside_root.yaml': line 13 holds the top-level key 'Plot' beside 'mesofrac'")
mesofrac_add_fail_test(duplicate_key "Parser failure at line 10 column 4: the key 'Field' is given twice in one block")
mesofrac_add_fail_test(control_character "Unexpected character code 7 at line 3 column 4")
# An input "file" that is a directory (or a device: /dev/zero would be read for ever).
file(MAKE_DIRECTORY ${fail_dir}/a_directory.yaml)
add_test(NAME fail_input_is_a_directory
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:mesofrac>|validate|a_directory.yaml"
                 "-DEXPECT=cannot read the input file 'a_directory.yaml': it is a directory, not a file"
                 -DOUTPUT=out.h5 -DWORKDIR=${fail_dir} -P ${PROJECT_SOURCE_DIR}/cmake/run_expect_failure.cmake)
add_test(NAME fail_input_is_a_device
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:mesofrac>|run|/dev/zero"
                 "-DEXPECT=cannot read the input file '/dev/zero': it is not a regular file"
                 -DOUTPUT=out.h5 -DWORKDIR=${fail_dir} -P ${PROJECT_SOURCE_DIR}/cmake/run_expect_failure.cmake)
set_tests_properties(fail_input_is_a_directory fail_input_is_a_device PROPERTIES LABELS "fail;input" RESOURCE_LOCK fail_workdir)
mesofrac_add_fail_test(zero_node_count "at 'mesofrac/Field/Grid/Node Counts': got \\[12, 0, 3\\]; must be a list of 3 integers")

mesofrac_add_fail_test(mesh_notch_deeper_than_beam
  "at 'mesofrac/Specimen/Notch Depth': got 0.05; must be >= 0 and smaller than the depth 0.04" COMMAND mesh)
mesofrac_add_fail_test(mesh_dmin_above_dmax
  "at 'mesofrac/Meso-Structure/Minimum Grain Diameter': got 0.012; must be smaller than Maximum Grain Diameter" COMMAND mesh)
mesofrac_add_fail_test(mesh_unreachable_fraction
  "at 'mesofrac/Meso-Structure/Aggregate Volume Fraction': got 0.95;.*no placement can reach it" COMMAND mesh)
mesofrac_add_fail_test(mesh_band_wider_than_beam
  "at 'mesofrac/Specimen/Band Width': got 0.2; must not exceed the beam length" COMMAND mesh)
mesofrac_add_fail_test(mesh_support_outside_beam
  "at 'mesofrac/Specimen/Overhang': got -0.01; must be >= 0 \\(the supports" COMMAND mesh)
mesofrac_add_fail_test(mesh_zero_depth "at 'mesofrac/Specimen/Depth': got 0; must be a number > 0" COMMAND mesh)
mesofrac_add_fail_test(mesh_negative_thickness "at 'mesofrac/Specimen/Thickness': got -0.04; must be a number > 0" COMMAND mesh)
mesofrac_add_fail_test(mesh_grain_larger_than_band
  "at 'mesofrac/Meso-Structure/Maximum Grain Diameter': got 0.05; maximum grain diameter 0.05 does not fit" COMMAND mesh)

mesofrac_add_fail_test(calibrate_on_a_beam
  "at 'mesofrac/Specimen/Type': got 'Three-Point Bend Beam'; calibration is done on a prism" COMMAND calibrate)

# The same on two ranks: still one message (from rank 0) and status 2.
mesofrac_mpi_prefix(mpi2 2)
string(REPLACE ";" "|" mpi2_list "${mpi2}")
add_test(NAME fail_negative_correlation_length_np2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${mpi2_list}|$<TARGET_FILE:mesofrac>|field|negative_correlation_length.yaml"
                 "-DEXPECT=must be a list of 3 numbers, each > 0" -DOUTPUT=out.h5 -DWORKDIR=${fail_dir}
                 -P ${PROJECT_SOURCE_DIR}/cmake/run_expect_failure.cmake)
set_tests_properties(fail_negative_correlation_length_np2 PROPERTIES LABELS "fail;input;mpi" PROCESSORS 2
                     RESOURCE_LOCK fail_workdir)

mesofrac_add_fail_test(run_cmod_without_notch
  "at 'mesofrac/Loading/Control': got 'CMOD'; CMOD control needs a notch" COMMAND run)
mesofrac_add_fail_test(run_plate_wider_than_band
  "at 'mesofrac/Loading/Plate Width': got 0.05; the plate must lie on the discrete band" COMMAND run)
mesofrac_add_fail_test(run_linear_tolerance_above_tolerance
  "at 'mesofrac/Solver/Linear Tolerance': got 0.001; must not exceed Solver/Tolerance" COMMAND run)
mesofrac_add_fail_test(run_stall_acceptance_below_one
  "at 'mesofrac/Solver/Stall Acceptance Factor': got 0.5; must be a number in \\[1, 1000000\\]" COMMAND run)
mesofrac_add_fail_test(run_on_a_prism "at 'mesofrac/Specimen/Type': got 'Prism'; a run breaks a beam" COMMAND run)
mesofrac_add_fail_test(run_tangent_with_cg
  "at 'mesofrac/Solver/Stiffness': got 'Tangent'; the consistent tangent is not symmetric: set Solver/Linear Solver to 'GMRES\\+Cholesky' or 'GMRES\\+MueLu' \\(got 'CG\\+MueLu'\\)" COMMAND run)
mesofrac_add_fail_test(run_tangent_with_cholesky
  "at 'mesofrac/Solver/Stiffness': got 'Tangent'; the consistent tangent is not symmetric: set Solver/Linear Solver to 'GMRES\\+Cholesky' or 'GMRES\\+MueLu' \\(got 'Cholesky'\\)" COMMAND run)
mesofrac_add_fail_test(run_with_klu2
  "at 'mesofrac/Solver/Linear Solver': got 'KLU2'; not for runs: Amesos2 KLU2 \\(Trilinos 13.2\\) returned wrong solutions" COMMAND run)
mesofrac_add_fail_test(run_free_rotations_with_subdivision
  "at 'mesofrac/Finite Elements/Interface Rotations': got 'Free'; free rotations need Meso-Structure/Interface Subdivision: 1" COMMAND run)
mesofrac_add_fail_test(mesh_interface_subdivision_too_large
  "at 'mesofrac/Meso-Structure/Interface Subdivision': got 9; must be an integer in \\[0, 8\\]" COMMAND mesh)
mesofrac_add_fail_test(run_energy_release_with_secant
  "at 'mesofrac/Loading/Dissipation Control': got 'After Peak'; energy release control needs Solver/Stiffness: Tangent" COMMAND run)

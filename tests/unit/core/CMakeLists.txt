foreach(name power_tessellation meso_structure contact_kinematics csl_law hex8_element beam_hex_mesh)
  mesofrac_add_unit_test(core_${name} test_${name}.cpp LIBS mesofrac::core LABELS "unit;core")
endforeach()
# The Hoover test compares hooverBeam with the shipped examples/hoover inputs.
target_compile_definitions(test_core_meso_structure PRIVATE MESOFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(name power_tessellation meso_structure contact_kinematics csl_law hex8_element beam_hex_mesh)
  mesofrac_add_unit_test(core_${name} test_${name}.cpp LIBS mesofrac::core LABELS "unit;core")
endforeach()

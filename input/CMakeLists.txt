add_library(mesofrac_input
  src/input_error.cpp
  src/validators.cpp
  src/schema.cpp)
add_library(mesofrac::input ALIAS mesofrac_input)
set_target_properties(mesofrac_input PROPERTIES EXPORT_NAME input OUTPUT_NAME mesofrac_input)
target_include_directories(mesofrac_input PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mesofrac_input PUBLIC mesofrac_teuchos)
mesofrac_set_target_options(mesofrac_input)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

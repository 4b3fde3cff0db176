add_library(mesofrac_io
  src/hdf5_file.cpp
  src/atomic_output.cpp
  src/xdmf_writer.cpp)
add_library(mesofrac::io ALIAS mesofrac_io)
set_target_properties(mesofrac_io PROPERTIES EXPORT_NAME io OUTPUT_NAME mesofrac_io)
target_include_directories(mesofrac_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mesofrac_io PUBLIC mesofrac_hdf5)
mesofrac_set_target_options(mesofrac_io)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

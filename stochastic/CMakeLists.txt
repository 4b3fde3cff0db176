add_library(mesofrac_stochastic
  src/random_engine.cpp
  src/standard_normal.cpp
  src/gauss_quadrature.cpp
  src/distribution.cpp
  src/grafted_gauss_weibull.cpp
  src/distribution_io.cpp
  src/nataf.cpp
  src/latin_hypercube.cpp
  src/correlation_annealing.cpp
  src/separable_eole.cpp
  src/eole_evaluator.cpp
  src/field_library.cpp)
add_library(mesofrac::stochastic ALIAS mesofrac_stochastic)
set_target_properties(mesofrac_stochastic PROPERTIES EXPORT_NAME stochastic OUTPUT_NAME mesofrac_stochastic)
target_include_directories(mesofrac_stochastic PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mesofrac_stochastic PUBLIC Eigen3::Eigen mesofrac_io)
mesofrac_set_target_options(mesofrac_stochastic)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

mesofrac_add_library(stochastic
  SOURCES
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
    src/field_library.cpp
  PUBLIC_DEPS Eigen3::Eigen mesofrac::io)

foreach(name
    standard_normal grafted_gauss_weibull nataf latin_hypercube correlation_annealing
    separable_eole eole_evaluator field_statistics field_library)
  mesofrac_add_unit_test(stochastic_${name} test_${name}.cpp LIBS mesofrac::stochastic LABELS "unit;stochastic")
endforeach()

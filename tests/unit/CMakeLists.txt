add_subdirectory(stochastic)
add_subdirectory(core)

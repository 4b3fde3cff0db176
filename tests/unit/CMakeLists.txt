add_subdirectory(stochastic)
add_subdirectory(core)
add_subdirectory(coupling)
add_subdirectory(app)

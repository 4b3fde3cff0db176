# Third-party dependencies, all from Debian 12 packages (see tools/install-deps.sh).

# Eigen before anything else whose module path could shadow Eigen's config (CGAL).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# NLopt's C++ library (libnlopt-cxx-dev): the optimizer of `mesofrac identify`.
find_package(NLopt CONFIG REQUIRED HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)

set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS C CXX)

# Trilinos 13.2 has no modern imported targets for packages; wrap Teuchos in one.
find_package(Teuchos CONFIG REQUIRED
  HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/Teuchos)
if(NOT TARGET mesofrac_teuchos)
  add_library(mesofrac_teuchos INTERFACE)
  target_include_directories(mesofrac_teuchos SYSTEM INTERFACE ${Teuchos_INCLUDE_DIRS} ${Teuchos_TPL_INCLUDE_DIRS})
  target_link_libraries(mesofrac_teuchos INTERFACE ${Teuchos_LIBRARIES} ${Teuchos_TPL_LIBRARIES} MPI::MPI_CXX)
endif()

# One interface target for HDF5 (the Debian parallel build, used serially on rank 0).
if(NOT TARGET mesofrac_hdf5)
  add_library(mesofrac_hdf5 INTERFACE)
  target_include_directories(mesofrac_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(mesofrac_hdf5 INTERFACE ${HDF5_C_LIBRARIES} MPI::MPI_C)
endif()

# Debian's interpreter, which has matplotlib, h5py and numpy (a pyenv shim on PATH may not).
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)

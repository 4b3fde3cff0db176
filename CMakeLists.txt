cmake_minimum_required(VERSION 3.21)

# Trilinos 13.2 on Debian is an MPI build: compile everything with the MPI wrappers
# unless the user chose compilers explicitly.
if(NOT DEFINED CMAKE_CXX_COMPILER AND NOT DEFINED ENV{CXX})
  find_program(MESOFRAC_MPICXX mpicxx)
  if(MESOFRAC_MPICXX)
    set(CMAKE_CXX_COMPILER "${MESOFRAC_MPICXX}")
  endif()
endif()
if(NOT DEFINED CMAKE_C_COMPILER AND NOT DEFINED ENV{CC})
  find_program(MESOFRAC_MPICC mpicc)
  if(MESOFRAC_MPICC)
    set(CMAKE_C_COMPILER "${MESOFRAC_MPICC}")
  endif()
endif()

project(mesofrac VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Implicit 3-D discrete meso-scale simulation of concrete fracture")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MESOFRAC_NATIVE "Compile for the host CPU (-march=native)" ON)
option(MESOFRAC_BUILD_TESTS "Build the test suite" ON)
option(MESOFRAC_LONG_TESTS "Also register the long checks (ctest label 'long'; hours, not in the default suite)" OFF)
option(MESOFRAC_LIBFUZZER "Build the libFuzzer target of the input checks (clang only; tools/fuzz.sh)" OFF)
option(MESOFRAC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (tools/sanitize.sh)" OFF)
option(MESOFRAC_BUILD_BENCHMARKS "Build the benchmark programs" ON)

find_program(MESOFRAC_CCACHE ccache)
if(MESOFRAC_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${MESOFRAC_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${MESOFRAC_CCACHE}")
endif()

# Sanitizers and fuzzing instrument every target (libraries included), so that a finding in a
# library is seen from any test or from the fuzzer. UB is fatal: a test cannot pass over it.
if(MESOFRAC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MESOFRAC_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MESOFRAC_LIBFUZZER needs clang (e.g. OMPI_CXX=clang++-14 with mpicxx; see tools/fuzz.sh)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(mesofracDependencies)
include(mesofracTargets)

# Build tree mirrors the install tree, so the executable finds its scripts
# (../share/mesofrac) the same way in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(MESOFRAC_BUILD_SHARE_DIR "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/mesofrac")

add_subdirectory(io)
add_subdirectory(stochastic)
add_subdirectory(core)
add_subdirectory(coupling)
add_subdirectory(input)
add_subdirectory(run)
add_subdirectory(study)
add_subdirectory(identify)
add_subdirectory(apps)

if(MESOFRAC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(MESOFRAC_BUILD_TESTS)
  enable_testing()
  include(mesofracTesting)
  add_subdirectory(tests)
endif()

include(mesofracPackage)

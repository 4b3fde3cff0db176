# Compile options and the library-target helper shared by all mesofrac targets.
#
# -march=native changes Eigen's vectorisation and with it the alignment of Eigen objects, which is
# part of the ABI: code that shares Eigen types with a mesofrac library must be compiled with the
# same flag, so for libraries it is a PUBLIC (exported) option.
function(mesofrac_set_target_options target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wno-unused-parameter>
    $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)
  if(MESOFRAC_NATIVE)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "LIBRARY")
      target_compile_options(${target} PUBLIC -march=native)
    else()
      target_compile_options(${target} PRIVATE -march=native)
    endif()
  endif()
endfunction()

# mesofrac_add_library(NAME EXPORT_NAME SOURCES ... PUBLIC_DEPS ...)
# A mesofrac library target mesofrac_<name> with alias mesofrac::<name>, public headers under
# include/ (installed), and the project's compile options.
function(mesofrac_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS" ${ARGN})
  add_library(mesofrac_${name} ${ARG_SOURCES})
  add_library(mesofrac::${name} ALIAS mesofrac_${name})
  set_target_properties(mesofrac_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME mesofrac_${name})
  target_include_directories(mesofrac_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(mesofrac_${name} PUBLIC ${ARG_PUBLIC_DEPS})
  if(MESOFRAC_SANITIZE)  # an instrumented static library needs the sanitizer runtimes wherever it is linked
    target_link_options(mesofrac_${name} INTERFACE -fsanitize=address,undefined)
  endif()
  mesofrac_set_target_options(mesofrac_${name})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

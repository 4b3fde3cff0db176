# Warning and optimisation flags, applied per target through mesofrac_set_target_options().
#
# -march=native changes Eigen's vectorisation and with it the alignment of Eigen objects, which is
# part of the ABI: code that shares Eigen types with a mesofrac library must be compiled with the
# same flag, so for libraries it is a PUBLIC (exported) option.
function(mesofrac_set_target_options target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wno-unused-parameter -Wno-maybe-uninitialized>)
  if(MESOFRAC_NATIVE)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "LIBRARY")
      target_compile_options(${target} PUBLIC -march=native)
    else()
      target_compile_options(${target} PRIVATE -march=native)
    endif()
  endif()
endfunction()

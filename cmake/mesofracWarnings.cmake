# Warning and optimisation flags, applied per target through mesofrac_set_target_options().
function(mesofrac_set_target_options target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wno-unused-parameter -Wno-maybe-uninitialized>)
  if(MESOFRAC_NATIVE)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
  endif()
endfunction()

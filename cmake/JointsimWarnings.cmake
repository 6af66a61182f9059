# One place that sets warnings and the floating-point contract for every target.
option(JOINTSIM_WERROR "Treat warnings as errors (on under CI)" OFF)
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  set(JOINTSIM_WERROR ON CACHE BOOL "" FORCE)
endif()

function(jointsim_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
  if(JOINTSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

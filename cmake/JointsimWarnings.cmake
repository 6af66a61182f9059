# One place that sets warnings and the floating-point contract for every target.
option(JOINTSIM_WERROR "Treat warnings as errors (on under CI)" OFF)
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  set(JOINTSIM_WERROR ON CACHE BOOL "" FORCE)
endif()

# -ffp-contract=off: no fused multiply-adds, so a result does not depend on the instruction set.
# -fno-math-errno: no code of ours reads errno after a math function, and without it GCC puts a
# branch to libm's sqrt (for errno on a negative argument) into every sqrt, which stops loops
# from vectorising; the values are IEEE's either way (sqrtss and sqrtps round alike).
function(jointsim_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off
                                           -fno-math-errno)
  if(JOINTSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC's -Wmaybe-uninitialized is flow-sensitive and ASan's instrumentation changes the flow it
  # sees: GCC 12 reports uninitialized reads inside libstdc++'s <regex> that the plain build
  # does not (GCC's manual: "these warnings are made optional because GCC may not be able to
  # determine when the code is correct in spite of appearing to have an error"). The plain build,
  # which CI runs first, keeps the warning as an error, so no finding of ours goes unseen.
  if((JOINTSIM_SANITIZE OR JOINTSIM_TSAN) AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

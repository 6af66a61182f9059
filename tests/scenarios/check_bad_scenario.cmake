# Runs `jointsim validate SCENARIO`, then `jointsim run SCENARIO --out OUT`, and checks that both
# fail the way the scenario file says and that the run wrote nothing.
# Usage: cmake -DJOINTSIM=<binary> -DSCENARIO=<file.yaml> -DOUT=<dir> -P check_bad_scenario.cmake
# The file's first line is `# expect: <regex>`; each must exit with status 2 (bad input) and
# its stderr must match the regex (CMake regex syntax, searched anywhere in stderr); the run
# must not create OUT.

foreach(variable JOINTSIM SCENARIO OUT)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "check_bad_scenario.cmake: -D${variable}=... is required")
  endif()
endforeach()

file(STRINGS "${SCENARIO}" first_line LIMIT_COUNT 1)
if(NOT first_line MATCHES "^# expect: (.+)$")
  message(FATAL_ERROR
    "${SCENARIO}: the first line must be '# expect: <regex>', got '${first_line}'")
endif()
set(expected_regex "${CMAKE_MATCH_1}")

execute_process(
  COMMAND "${JOINTSIM}" validate "${SCENARIO}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors)

if(NOT status STREQUAL "2")
  message(FATAL_ERROR
    "jointsim validate ${SCENARIO}: expected exit status 2 (bad input), got '${status}'\n"
    "stdout:\n${output}\nstderr:\n${errors}")
endif()
if(NOT errors MATCHES "${expected_regex}")
  message(FATAL_ERROR
    "jointsim validate ${SCENARIO}: stderr does not match the expected regex\n"
    "expected: ${expected_regex}\n"
    "stderr:   ${errors}")
endif()
message(STATUS "${SCENARIO}: rejected as expected: ${errors}")

file(REMOVE_RECURSE "${OUT}")
execute_process(
  COMMAND "${JOINTSIM}" run "${SCENARIO}" --out "${OUT}" --quiet
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors)
if(NOT status STREQUAL "2")
  message(FATAL_ERROR
    "jointsim run ${SCENARIO}: expected exit status 2 (bad input), got '${status}'\n"
    "stdout:\n${output}\nstderr:\n${errors}")
endif()
if(NOT errors MATCHES "${expected_regex}")
  message(FATAL_ERROR
    "jointsim run ${SCENARIO}: stderr does not match the expected regex\n"
    "expected: ${expected_regex}\n"
    "stderr:   ${errors}")
endif()
if(EXISTS "${OUT}")
  message(FATAL_ERROR "jointsim run ${SCENARIO}: wrote ${OUT} although the scenario is bad")
endif()
message(STATUS "${SCENARIO}: run exits 2, nothing written")

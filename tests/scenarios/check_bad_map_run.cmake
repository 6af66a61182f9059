# `jointsim run` on a scenario whose OpenDRIVE map is bad: exit status 2, the map's
# `FILE:LINE: what` on stderr, and nothing written (the output folder is not even made).
# Usage: cmake -DJOINTSIM=<binary> -DSCENARIO=<file.yaml> -DOUT=<dir> -P check_bad_map_run.cmake
file(REMOVE_RECURSE "${OUT}")
execute_process(
  COMMAND "${JOINTSIM}" run "${SCENARIO}" --out "${OUT}" --quiet
  RESULT_VARIABLE status
  ERROR_VARIABLE errors)
if(NOT status STREQUAL "2")
  message(FATAL_ERROR "jointsim run ${SCENARIO}: expected exit status 2, got '${status}'\n${errors}")
endif()
if(NOT errors MATCHES "\\.xodr:[0-9]+: ")
  message(FATAL_ERROR "jointsim run ${SCENARIO}: no FILE:LINE in the error: ${errors}")
endif()
if(EXISTS "${OUT}")
  message(FATAL_ERROR "jointsim run ${SCENARIO}: wrote ${OUT} although the map is bad")
endif()
message(STATUS "${SCENARIO}: exit 2, nothing written: ${errors}")

# Runs one scenario three times (1, 2 and 3 threads) and fails unless metrics.json and trace.csv
# (and detections.csv, when the run has a lidar) are byte-identical.
# Usage: cmake -DJOINTSIM=... -DSCENARIO=... -DOUT=... [-DSETS=key=value|key=value]
#        -P check_determinism.cmake   (SETS: --set overrides, separated by |)
set(overrides)
if(DEFINED SETS)
  string(REPLACE "|" ";" sets "${SETS}")
  foreach(set ${sets})
    list(APPEND overrides --set ${set})
  endforeach()
endif()
foreach(threads 1 2 3)
  execute_process(
    COMMAND ${JOINTSIM} run ${SCENARIO} ${overrides} --out ${OUT}/threads_${threads}
            --threads ${threads} --quiet
    RESULT_VARIABLE status ERROR_VARIABLE stderr)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "run with ${threads} thread(s) exited ${status}: ${stderr}")
  endif()
endforeach()
foreach(threads 2 3)
  set(files metrics.json trace.csv)
  if(EXISTS ${OUT}/threads_1/detections.csv)
    list(APPEND files detections.csv)
  endif()
  foreach(file ${files})
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/threads_1/${file}
        ${OUT}/threads_${threads}/${file}
      RESULT_VARIABLE differ)
    if(NOT differ EQUAL 0)
      message(FATAL_ERROR "${file} differs between 1 and ${threads} threads for ${SCENARIO}")
    endif()
  endforeach()
endforeach()
file(READ ${OUT}/threads_1/metrics.json metrics)
string(REGEX MATCH "\"state_hash\": \"0x[0-9a-f]+\"" hash "${metrics}")
if(hash STREQUAL "")
  message(FATAL_ERROR "metrics.json has no state_hash")
endif()
message(STATUS "identical outputs, ${hash}")

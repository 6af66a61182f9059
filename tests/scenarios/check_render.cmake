# Runs one scenario without and with rendering (--render) and fails unless metrics.json and
# trace.csv are byte-identical (state_hash included) and the rendered run wrote its frames.
# Usage: cmake -DJOINTSIM=... -DSCENARIO=... -DOUT=... -DDURATION=... -P check_render.cmake
foreach(mode off on)
  set(extra "")
  if(mode STREQUAL "on")
    set(extra --render --set render.every=10)
  endif()
  execute_process(
    COMMAND ${JOINTSIM} run ${SCENARIO} --out ${OUT}/${mode} --set duration_s=${DURATION} --quiet
            ${extra}
    RESULT_VARIABLE status ERROR_VARIABLE stderr)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "run with rendering ${mode} exited ${status}: ${stderr}")
  endif()
endforeach()
foreach(file metrics.json trace.csv)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/off/${file} ${OUT}/on/${file}
    RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${file} differs with rendering on")
  endif()
endforeach()
if(EXISTS ${OUT}/off/frames)
  message(FATAL_ERROR "the run without rendering wrote frames")
endif()
foreach(frame bev_000000.png chase_000000.png bev_000030.png chase_000030.png)
  if(NOT EXISTS ${OUT}/on/frames/${frame})
    message(FATAL_ERROR "frames/${frame} is missing")
  endif()
endforeach()
file(READ ${OUT}/on/timings.json timings)
if(NOT timings MATCHES "\"render.bev\"")
  message(FATAL_ERROR "timings.json has no render.bev stage")
endif()
file(READ ${OUT}/on/metrics.json metrics)
string(REGEX MATCH "\"state_hash\": \"0x[0-9a-f]+\"" hash "${metrics}")
message(STATUS "identical outputs with and without rendering, ${hash}")

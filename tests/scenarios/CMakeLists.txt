# Scenario files run through the jointsim binary.

# Malformed scenarios: each bad/*.yaml must make `jointsim validate` and `jointsim run` exit with
# status 2 and an error on stderr matching the regex on its first line (`# expect: <regex>`), and
# the run must write nothing (check_bad_scenario.cmake).
file(GLOB JOINTSIM_BAD_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad/*.yaml)
foreach(scenario ${JOINTSIM_BAD_SCENARIOS})
  get_filename_component(stem ${scenario} NAME_WE)
  add_test(NAME scenario_bad_${stem}
    COMMAND ${CMAKE_COMMAND}
      -DJOINTSIM=$<TARGET_FILE:jointsim>
      -DSCENARIO=${scenario}
      -DOUT=${CMAKE_BINARY_DIR}/bad_scenario_out/${stem}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_scenario.cmake)
  set_tests_properties(scenario_bad_${stem} PROPERTIES LABELS scenario TIMEOUT 60)
endforeach()

# A run on a bad OpenDRIVE map stops before writing anything (check_bad_map_run.cmake).
add_test(NAME scenario_bad_map_run_writes_nothing
  COMMAND ${CMAKE_COMMAND}
    -DJOINTSIM=$<TARGET_FILE:jointsim>
    -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/bad/opendrive_missing_road.yaml
    -DOUT=${CMAKE_BINARY_DIR}/bad_map_run_out
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_map_run.cmake)
set_tests_properties(scenario_bad_map_run_writes_nothing PROPERTIES LABELS scenario TIMEOUT 60)

# ----------------------------------------------------------------------------------------------
# Scenario regressions (added by the lead)
# Every scenarios/ci/*.yaml runs to the end and must meet its `expect:` bounds (exit status 0).
file(GLOB JOINTSIM_CI_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/ci/*.yaml)
foreach(scenario ${JOINTSIM_CI_SCENARIOS})
  get_filename_component(stem ${scenario} NAME_WE)
  add_test(NAME scenario_ci_${stem}
    COMMAND $<TARGET_FILE:jointsim> run ${scenario} --out ${CMAKE_BINARY_DIR}/scenario_out/${stem}
            --quiet)
  set_tests_properties(scenario_ci_${stem} PROPERTIES LABELS scenario TIMEOUT 600)
endforeach()

# Determinism: the same scenario run twice (1 and 2 threads) writes identical metrics.json and
# trace.csv, state_hash included.
foreach(stem town01_traffic_short town10_traffic_short lidar_town01_short)
  add_test(NAME scenario_determinism_${stem}
    COMMAND ${CMAKE_COMMAND}
      -DJOINTSIM=$<TARGET_FILE:jointsim>
      -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/ci/${stem}.yaml
      -DOUT=${CMAKE_BINARY_DIR}/determinism_out/${stem}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.cmake)
  set_tests_properties(scenario_determinism_${stem} PROPERTIES LABELS scenario TIMEOUT 600)
endforeach()
# With a latency, 2 and 3 threads run a scan's perception beside the rest of the tick and the
# next scan (LidarSensing::ScanAndPerceive), 1 thread one after the other: the same outputs. In
# rain, so the weather filter's removals (metrics.json's detection.weather) are checked too.
add_test(NAME scenario_determinism_lidar_town01_short_latency
  COMMAND ${CMAKE_COMMAND}
    -DJOINTSIM=$<TARGET_FILE:jointsim>
    -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/ci/lidar_town01_short.yaml
    "-DSETS=perception.latency_ticks=2|lidar.weather.rain_mm_per_h=10|duration_s=10"
    -DOUT=${CMAKE_BINARY_DIR}/determinism_out/lidar_town01_short_latency
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.cmake)
set_tests_properties(scenario_determinism_lidar_town01_short_latency
  PROPERTIES LABELS scenario TIMEOUT 600)

# The thread count's default and JOINTSIM_THREADS (check_threads_default.cmake).
add_test(NAME scenario_threads_default
  COMMAND ${CMAKE_COMMAND}
    -DJOINTSIM=$<TARGET_FILE:jointsim>
    -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/ci/lidar_town01_short.yaml
    -DOUT=${CMAKE_BINARY_DIR}/threads_default_out
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_threads_default.cmake)
set_tests_properties(scenario_threads_default PROPERTIES LABELS scenario TIMEOUT 300)

# Rendering never changes results: a short lidar run without and with frames (check_render.cmake).
add_test(NAME scenario_render_same_results
  COMMAND ${CMAKE_COMMAND}
    -DJOINTSIM=$<TARGET_FILE:jointsim>
    -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/ci/lidar_town01_short.yaml
    -DOUT=${CMAKE_BINARY_DIR}/render_out
    -DDURATION=2
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render.cmake)
set_tests_properties(scenario_render_same_results PROPERTIES LABELS scenario TIMEOUT 300)

# The shipped scenarios must all validate.
file(GLOB JOINTSIM_SHIPPED_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${JOINTSIM_SHIPPED_SCENARIOS})
  get_filename_component(stem ${scenario} NAME_WE)
  add_test(NAME scenario_validate_${stem} COMMAND $<TARGET_FILE:jointsim> validate ${scenario})
  set_tests_properties(scenario_validate_${stem} PROPERTIES LABELS scenario TIMEOUT 60)
endforeach()

# Issue 16's tracking bars on the CI lidar scenario's three seeds (7, 8, 9).
add_test(NAME tracking_bars
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tracking_bars_test.py
          $<TARGET_FILE:jointsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tracking_bars PROPERTIES LABELS scenario TIMEOUT 600)

# scripts/report.py on small hand-made outputs (Debian's matplotlib is under /usr/bin/python3).
add_test(NAME report_py COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/scripts/report_test.py)
set_tests_properties(report_py PROPERTIES LABELS scripts TIMEOUT 300)
# report.md and report.html of real runs (one with frames, three compared) agree cell by cell and
# render in headless Chromium (scripts/setup installs Debian's chromium; missing, it fails).
add_test(NAME report_browser
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/scripts/report_browser_test.py
          $<TARGET_FILE:jointsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser PROPERTIES LABELS scripts TIMEOUT 120)
# The detection figures of metrics.json recomputed from detections.csv (standard library only).
add_test(NAME detection_recompute
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/scripts/recompute_test.py $<TARGET_FILE:jointsim>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(detection_recompute PROPERTIES LABELS scripts TIMEOUT 300)

# Golden results: every scenarios/ci/ scenario and the paper's 40-minute drives, run with 2
# threads, must give the state_hash in tests/golden/state_hashes.txt (made with 1 thread).
add_test(NAME golden_state_hashes
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/golden.py check $<TARGET_FILE:jointsim>
          --threads 2)
set_tests_properties(golden_state_hashes PROPERTIES LABELS scenario TIMEOUT 900)

# Every C++ file is clang-formatted (.clang-format at the root): the house style is checked, not
# hoped for. `git ls-files` keeps build trees and generated files out.
# scripts/setup installs clang-format; without it the test fails rather than disappears.
add_test(NAME clang_format_clean
  COMMAND sh -c "git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run -Werror"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(clang_format_clean PROPERTIES LABELS style TIMEOUT 120)

# Graceful interruption: a real run signalled once (SIGINT, SIGTERM) writes every output for the
# ticks so far and exits 130 / 143; signalled twice it exits at once.
add_test(NAME scenario_interrupt
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/scripts/interrupt_test.py
          $<TARGET_FILE:jointsim> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/interrupt_out)
set_tests_properties(scenario_interrupt PROPERTIES LABELS scenario TIMEOUT 300)

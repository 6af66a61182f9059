# The scenario fuzzer (JOINTSIM_FUZZ, clang, scripts/fuzz) and the replay of its committed inputs
# in every build (ctest fuzz_regressions).
add_library(jointsim_fuzz_check STATIC scenario_input.cpp)
target_link_libraries(jointsim_fuzz_check PUBLIC jointsim_sim)
jointsim_set_warnings(jointsim_fuzz_check)

if(JOINTSIM_FUZZ)
  add_executable(scenario_fuzzer scenario_fuzzer.cpp)
  target_link_libraries(scenario_fuzzer PRIVATE jointsim_fuzz_check)
  target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
  jointsim_set_warnings(scenario_fuzzer)
endif()

if(BUILD_TESTING)
  add_executable(fuzz_replay replay_main.cpp)
  target_link_libraries(fuzz_replay PRIVATE jointsim_fuzz_check)
  jointsim_set_warnings(fuzz_replay)
  # Crashers and regressions the fuzzer found, the seed corpus (every shipped and bad scenario).
  add_test(NAME fuzz_regressions
    COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${PROJECT_SOURCE_DIR}/scenarios
            ${PROJECT_SOURCE_DIR}/tests/scenarios/bad)
  set_tests_properties(fuzz_regressions PROPERTIES LABELS fuzz TIMEOUT 300)
endif()

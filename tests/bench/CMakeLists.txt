# Google Benchmark targets (not run by ctest: timings belong in benchmarks, not tests).
file(GLOB JOINTSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${JOINTSIM_BENCH_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE jointsim_sim benchmark::benchmark)
  jointsim_set_warnings(${stem})
endforeach()

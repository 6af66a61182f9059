add_library(jointsim_core
  oriented_box.cpp
  pose2.cpp
  polyline.cpp
  profiler.cpp
  spool.cpp
)
target_include_directories(jointsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jointsim_core PUBLIC Eigen3::Eigen)
jointsim_set_warnings(jointsim_core)

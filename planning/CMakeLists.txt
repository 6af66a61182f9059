# jointsim_planning: depends on core only (DESIGN.md "Modules and what each may include").
add_library(jointsim_planning
  bounding_lines.cpp
  bspline.cpp
  collision_check.cpp
  local_planner.cpp
  speed_planner.cpp
  waypoints.cpp
)
target_include_directories(jointsim_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jointsim_planning PUBLIC jointsim_core Eigen3::Eigen)
jointsim_set_warnings(jointsim_planning)

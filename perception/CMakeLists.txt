# Lidar perception (the paper's "Lidar perception" section): point cloud in, obstacles out.
# Depends on core, Eigen and oneTBB (its stages' parallel loops); knows nothing of the simulator.
add_library(jointsim_perception
  deskew.cpp
  weather_filter.cpp
  preprocess.cpp
  ground.cpp
  dbscan.cpp
  cluster_merge.cpp
  convex_hull.cpp
  lshape.cpp
  classifier.cpp
  map_filter.cpp
  ego_motion.cpp
  motion_models.cpp
  imm.cpp
  hungarian.cpp
  registration.cpp
  silhouette.cpp
  tracker.cpp
  pipeline.cpp
)
target_include_directories(jointsim_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jointsim_perception PUBLIC jointsim_core Eigen3::Eigen TBB::tbb)
jointsim_set_warnings(jointsim_perception)

# Leaf utilities of the simulator: standard library only, included by any part of sim.
add_library(jointsim_sim_common atomic_file.cpp stop_signal.cpp)
target_include_directories(jointsim_sim_common PUBLIC ${PROJECT_SOURCE_DIR})
jointsim_set_warnings(jointsim_sim_common)

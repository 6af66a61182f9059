target_sources(jointsim_sim PRIVATE ground_truth.cpp planner_ego.cpp)

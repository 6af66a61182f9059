target_sources(jointsim_sim PRIVATE traffic.cpp)

target_sources(jointsim_sim PRIVATE route.cpp)

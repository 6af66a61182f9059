target_sources(jointsim_sim PRIVATE vehicle_model.cpp physics.cpp bicycle.cpp)

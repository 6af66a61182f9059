target_sources(jointsim_sim PRIVATE trace.cpp tick_timings.cpp run_profile.cpp report.cpp)

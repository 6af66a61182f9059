target_sources(jointsim_sim PRIVATE atomic_file.cpp trace.cpp tick_timings.cpp run_profile.cpp report.cpp)

target_sources(jointsim_sim PRIVATE
  sensing.cpp
  save_clouds.cpp
)

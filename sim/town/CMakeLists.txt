target_sources(jointsim_sim PRIVATE
  town.cpp
  road_network.cpp
  connectors.cpp
  presets.cpp
  mesh.cpp
  geometry.cpp
  decorations.cpp
)

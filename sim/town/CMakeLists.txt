find_package(pugixml REQUIRED)
target_sources(jointsim_sim PRIVATE
  town.cpp
  road_network.cpp
  connectors.cpp
  presets.cpp
  mesh.cpp
  geometry.cpp
  decorations.cpp
  opendrive/odr_parse.cpp
  opendrive/reference_line.cpp
  opendrive/lane_geometry.cpp
  opendrive/odr_lanes.cpp
  opendrive/odr_turnarounds.cpp
  opendrive/odr_lights.cpp
  opendrive/odr_geometry.cpp
  opendrive/odr_town.cpp
)
target_link_libraries(jointsim_sim PRIVATE pugixml::pugixml)
# OpenDRIVE maps named by a relative path are found from the repository root.
target_compile_definitions(jointsim_sim PRIVATE JOINTSIM_REPOSITORY_ROOT="${PROJECT_SOURCE_DIR}")

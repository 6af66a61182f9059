target_sources(jointsim_sim PRIVATE scenario_modules.cpp scenario_actors.cpp
  scenario_loader.cpp
  scenario_overrides.cpp
  scenario_sections.cpp
  yaml_reader.cpp)

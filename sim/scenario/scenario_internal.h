#pragma once
// The two stages of LoadScenario after parsing (private to sim/scenario):
// `--set key.path=value` overrides applied to the YAML tree (scenario_overrides.cpp), then the
// tree converted into a checked Scenario, one reader per section (scenario_sections.cpp).

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/scenario/yaml_reader.h"

namespace jointsim::sim::detail {

struct Override {
  std::string text;               ///< as given: "traffic.vehicles=20"
  std::vector<std::string> keys;  ///< path components: {"traffic", "vehicles"}
  std::string path;               ///< dotted: "traffic.vehicles"
  YAML::Node value;               ///< the text after '=', parsed as YAML
};

/// Splits each text at its first '=' and parses the value. Under `expect`, the metric name
/// keeps its dots: "expect.collisions.npc_npc.max=0" has keys {expect, collisions.npc_npc, max}.
/// Throws ScenarioError ("--set TEXT: ...") for a missing '=', an empty key or bad YAML.
std::vector<Override> ParseOverrides(const std::vector<std::string>& texts);

/// Sets the value at the override's path in root (a map), creating maps along the way.
/// Throws ScenarioError when the path goes through a value that is not a map.
void ApplyOverride(YAML::Node root, const Override& override_value);

/// The origins a ReadContext needs to name overrides in errors.
std::vector<OverrideOrigin> OverrideOrigins(const std::vector<Override>& overrides);

/// Reads every section of root (a map, overrides applied) into scenario: keys, types and
/// ranges checked, marks recorded in context.marks.
void ReadScenario(const ReadContext& context, const YAML::Node& root, Scenario& scenario);

/// Scripted actors and their events (scenario_actors.cpp); events need the actors read first.
void ReadActors(const ReadContext& context, const Field& field, std::vector<ActorConfig>& actors);
void ReadEvents(const ReadContext& context, const Field& field, const std::vector<ActorConfig>& actors,
                std::vector<EventConfig>& events);

/// The module sections (scenario_modules.cpp).
void ReadPerception(const ReadContext& context, const Field& field, PerceptionConfig& perception);
void ReadLidar(const ReadContext& context, const Field& field, LidarConfig& lidar);
void ReadPlanner(const ReadContext& context, const Field& field, planning::PlannerConfig& planner);
void ReadControl(const ReadContext& context, const Field& field, control::ControllerConfig& control);
/// The `render:` section (scenario_render.cpp); a block turns rendering on unless it says
/// `enabled: false`.
void ReadRender(const ReadContext& context, const Field& field, RenderConfig& render);

}  // namespace jointsim::sim::detail

#pragma once
// The two stages of LoadScenario after parsing (private to sim/scenario):
// `--set key.path=value` overrides applied to the YAML tree (scenario_overrides.cpp), then the
// tree converted into a checked Scenario by the field lists of schema.h.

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

/// Reads every section of root (a map, overrides applied) into scenario by the schema
/// (schema.h): keys, types and ranges checked, marks recorded in context.marks.
void ReadScenario(const ReadContext& context, const YAML::Node& root, Scenario& scenario);

/// The list-valued top-level keys, read and written on the Scenario (owner) by hand: actors
/// and events item by item with the ActorSchema and EventSchema lists (scenario_actors.cpp),
/// expect as a map of metric names (scenario_sections.cpp).
void ReadActorList(const ReadContext& context, const Field& field, void* scenario);
void ReadEventList(const ReadContext& context, const Field& field, void* scenario);
void ReadExpectMap(const ReadContext& context, const Field& field, void* scenario);
void WriteActorList(YAML::Emitter& out, const void* scenario);
void WriteEventList(YAML::Emitter& out, const void* scenario);
void WriteExpectMap(YAML::Emitter& out, const void* scenario);

}  // namespace jointsim::sim::detail

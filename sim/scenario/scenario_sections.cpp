// The scenario document read by its field list (schema_scenario.cpp), and the `expect:` map,
// whose keys are metric names rather than a fixed list.

#include "sim/scenario/scenario_internal.h"
#include "sim/scenario/schema.h"

namespace jointsim::sim::detail {
namespace {

ExpectBound ReadExpectEntry(const ReadContext& context, const Field& entry) {
  if (entry.key.empty()) Fail(context, entry, "the metric name must not be empty");
  const Fields fields = ReadMap(context, entry, {"min", "max"});
  ExpectBound bound;
  bound.metric = entry.key;
  bound.line = ToSourceMark(entry.mark).line;
  const Field* min = fields.Find("min");
  const Field* max = fields.Find("max");
  if (!min && !max) Fail(context, entry, "an expect entry needs min and/or max");
  if (min) bound.min = ReadDouble(context, *min);
  if (max) bound.max = ReadDouble(context, *max);
  if (min && max && *bound.min > *bound.max) {
    Fail(
        context, *max,
        "min (" + FormatNumber(*bound.min) + ") must be <= max (" + FormatNumber(*bound.max) + ")");
  }
  return bound;
}

}  // namespace

void ReadExpectMap(const ReadContext& context, const Field& field, void* scenario) {
  const Fields entries = ReadMap(context, field, {});
  auto& expect = static_cast<Scenario*>(scenario)->expect;
  expect.clear();
  for (const auto& entry : entries.items) expect.push_back(ReadExpectEntry(context, entry));
}

void WriteExpectMap(YAML::Emitter& out, const void* scenario) {
  out << YAML::BeginMap;
  for (const ExpectBound& bound : static_cast<const Scenario*>(scenario)->expect) {
    out << YAML::Key << bound.metric << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (bound.min) out << YAML::Key << "min" << YAML::Value << schema::FormatDouble(*bound.min);
    if (bound.max) out << YAML::Key << "max" << YAML::Value << schema::FormatDouble(*bound.max);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void ReadScenario(const ReadContext& context, const YAML::Node& root, Scenario& scenario) {
  schema::ReadSection(context, root, "", schema::ScenarioSchema(), &scenario);
}

}  // namespace jointsim::sim::detail

// LoadScenario: file -> YAML tree -> overrides -> checked Scenario. The per-section readers are
// in scenario_sections.cpp, overrides in scenario_overrides.cpp, typed reading in yaml_reader.cpp.

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_internal.h"

namespace jointsim::sim {
namespace {

std::string ReadFileText(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw ScenarioError(path + ": cannot read scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw ScenarioError(path + ": cannot read scenario file");
  return text.str();
}

std::string AtMark(const std::string& path, const YAML::Mark& mark) {
  const SourceMark m = detail::ToSourceMark(mark);
  if (m.line == 0) return path;
  return path + ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
}

/// Parses the one YAML document of the file; its top level must be a map.
YAML::Node ParseDocument(const std::string& path) {
  const std::string text = ReadFileText(path);
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(AtMark(path, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (documents.empty() || documents[0].IsNull()) {
    throw ScenarioError(path + ": the scenario is empty (expected a map with at least 'name')");
  }
  if (documents.size() > 1) {
    throw ScenarioError(AtMark(path, documents[1].Mark()) + ": expected one YAML document, found " +
                        std::to_string(documents.size()));
  }
  if (!documents[0].IsMap()) {
    throw ScenarioError(AtMark(path, documents[0].Mark()) +
                        ": the top level must be a map of keys, got " +
                        detail::Describe(documents[0]));
  }
  return documents[0];
}

}  // namespace

SourceMark Scenario::MarkOf(const std::string& key_path) const {
  const auto found = marks.find(key_path);
  return found == marks.end() ? SourceMark{} : found->second;
}

ScenarioError MakeScenarioError(const Scenario& scenario, const std::string& key_path,
                                const std::string& message) {
  const auto override_origin = scenario.override_origins.find(key_path);
  if (override_origin != scenario.override_origins.end()) {
    return ScenarioError(detail::FormatError(override_origin->second, {}, key_path, message));
  }
  return ScenarioError(
      detail::FormatError(scenario.source_path, scenario.MarkOf(key_path), key_path, message));
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root = ParseDocument(path);
  const std::vector<detail::Override> parsed = detail::ParseOverrides(overrides);
  for (const auto& override_value : parsed) detail::ApplyOverride(root, override_value);

  // Built in a local and returned only when every key has been read and checked.
  Scenario scenario;
  scenario.source_path = path;
  const detail::ReadContext context{path, detail::OverrideOrigins(parsed), &scenario.marks};
  detail::ReadScenario(context, root, scenario);
  for (const auto& origin : context.overrides)
    scenario.override_origins[origin.path] = origin.label;
  return scenario;
}

}  // namespace jointsim::sim

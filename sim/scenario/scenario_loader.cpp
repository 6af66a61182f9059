// LoadScenario: file -> YAML tree -> overrides -> checked Scenario. The per-section readers are
// in scenario_sections.cpp, overrides in scenario_overrides.cpp, typed reading in yaml_reader.cpp.

#include <yaml-cpp/eventhandler.h>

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

/// Records where each document's first node is, without building the nodes.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;

  void OnDocumentStart(const YAML::Mark&) override { in_document_start_ = true; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnMapEnd() override {}

 private:
  void Node(const YAML::Mark& mark) {
    if (in_document_start_) marks.push_back(mark);
    in_document_start_ = false;
  }
  bool in_document_start_ = false;
};

/// How many documents the text holds (at most kMaxDocuments are counted) and where the second
/// starts. yaml-cpp 0.7 never consumes a ',' outside a flow collection: its LoadAll returns
/// empty documents at that place forever, eating memory (found by the fuzzer,
/// tests/fuzz/regressions/stray_comma_hang.yaml). A document that starts where the one before
/// it started is therefore a syntax error at that place.
std::vector<YAML::Mark> DocumentMarks(const std::string& path, const std::string& text) {
  constexpr size_t kMaxDocuments = 100;
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  try {
    while (starts.marks.size() < kMaxDocuments && parser.HandleNextDocument(starts)) {
      const auto& m = starts.marks;
      if (m.size() >= 2 && m[m.size() - 1].pos == m[m.size() - 2].pos) {
        throw ScenarioError(AtMark(path, m.back()) +
                            ": YAML syntax error: unexpected character (a ',' outside [] or {}?)");
      }
    }
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(AtMark(path, e.mark) + ": YAML syntax error: " + e.msg);
  }
  return starts.marks;
}

/// Parses the one YAML document of the text (read from path); its top level must be a map.
YAML::Node ParseDocument(const std::string& path, const std::string& text) {
  const std::vector<YAML::Mark> documents = DocumentMarks(path, text);
  YAML::Node root;
  try {
    root = YAML::Load(text);  // the first document
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(AtMark(path, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (documents.empty() || root.IsNull()) {
    throw ScenarioError(path + ": the scenario is empty (expected a map with at least 'name')");
  }
  if (documents.size() > 1) {
    throw ScenarioError(AtMark(path, documents[1]) + ": expected one YAML document, found " +
                        std::to_string(documents.size()));
  }
  if (!root.IsMap()) {
    throw ScenarioError(AtMark(path, root.Mark()) + ": the top level must be a map of keys, got " +
                        detail::Describe(root));
  }
  return root;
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
  return LoadScenarioText(ReadFileText(path), path, overrides);
}

Scenario LoadScenarioText(const std::string& text, const std::string& path,
                          const std::vector<std::string>& overrides) {
  YAML::Node root = ParseDocument(path, text);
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

#include "sim/scenario/scenario_internal.h"

namespace jointsim::sim::detail {
namespace {

std::vector<std::string> SplitDots(const std::string& path) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

std::string JoinDots(const std::vector<std::string>& parts, size_t begin, size_t end) {
  std::string joined;
  for (size_t i = begin; i < end; ++i) joined += (i == begin ? "" : ".") + parts[i];
  return joined;
}

/// Metric names under `expect` are dotted metrics.json paths, so they stay one key.
std::vector<std::string> KeysOf(const std::string& path) {
  std::vector<std::string> parts = SplitDots(path);
  if (parts.size() < 3 || parts[0] != "expect") return parts;
  const bool bound = parts.back() == "min" || parts.back() == "max";
  const size_t metric_end = bound ? parts.size() - 1 : parts.size();
  std::vector<std::string> keys = {parts[0], JoinDots(parts, 1, metric_end)};
  if (bound) keys.push_back(parts.back());
  return keys;
}

[[noreturn]] void FailOverride(const std::string& text, const std::string& path,
                               const std::string& message) {
  throw ScenarioError(FormatError("--set " + text, {}, path, message));
}

Override ParseOverride(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw ScenarioError("--set " + text + ": expected key.path=value");
  }
  Override result;
  result.text = text;
  result.path = text.substr(0, equals);
  result.keys = KeysOf(result.path);
  for (const auto& key : result.keys) {
    if (key.empty()) FailOverride(text, result.path, "empty key name in the path");
  }
  try {
    result.value = YAML::Load(text.substr(equals + 1));
  } catch (const YAML::ParserException& e) {
    FailOverride(text, result.path, "the value is not valid YAML: " + e.msg);
  }
  return result;
}

}  // namespace

std::vector<Override> ParseOverrides(const std::vector<std::string>& texts) {
  std::vector<Override> overrides;
  overrides.reserve(texts.size());
  for (const auto& text : texts) overrides.push_back(ParseOverride(text));
  return overrides;
}

void ApplyOverride(YAML::Node root, const Override& override_value) {
  // yaml-cpp nodes are references: `node = other` would overwrite the node's content in the
  // tree, so walking down uses reset(), which only rebinds the handle.
  YAML::Node current;
  current.reset(root);
  const auto& keys = override_value.keys;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node child = current[keys[i]];
    if (!child.IsDefined() || child.IsNull()) {
      current[keys[i]] = YAML::Node(YAML::NodeType::Map);
      child.reset(current[keys[i]]);
    } else if (!child.IsMap()) {
      const std::string path = JoinDots(keys, 0, i + 1);
      FailOverride(override_value.text, path,
                   "cannot set '" + override_value.path + "': '" + path + "' is " +
                       Describe(child) + ", not a map");
    }
    current.reset(child);
  }
  current[keys.back()] = override_value.value;
}

std::vector<OverrideOrigin> OverrideOrigins(const std::vector<Override>& overrides) {
  std::vector<OverrideOrigin> origins;
  origins.reserve(overrides.size());
  for (const auto& o : overrides) origins.push_back({o.path, "--set " + o.text});
  return origins;
}

}  // namespace jointsim::sim::detail

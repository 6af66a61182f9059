#include "sim/scenario/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace jointsim::sim::detail {
namespace {

bool Covers(const std::string& override_path, const std::string& key_path) {
  if (key_path.size() < override_path.size()) return false;
  if (key_path.compare(0, override_path.size(), override_path) != 0) return false;
  return key_path.size() == override_path.size() || key_path[override_path.size()] == '.';
}

/// The override that set key_path (the longest covering path; the later one on a tie).
const OverrideOrigin* OverrideFor(const ReadContext& context, const std::string& key_path) {
  const OverrideOrigin* best = nullptr;
  for (const auto& origin : context.overrides) {
    if (Covers(origin.path, key_path) && (!best || origin.path.size() >= best->path.size())) {
      best = &origin;
    }
  }
  return best;
}

void RequireScalar(const ReadContext& context, const Field& field, const std::string& expected) {
  if (!field.value.IsScalar())
    Fail(context, field, "expected " + expected + ", got " + Describe(field.value));
}

}  // namespace

const Field* Fields::Find(std::string_view key) const {
  for (const auto& field : items) {
    if (field.key == key) return &field;
  }
  return nullptr;
}

std::string FormatError(const std::string& origin, const SourceMark& mark,
                        const std::string& key_path, const std::string& message) {
  std::ostringstream out;
  out << origin;
  if (mark.line > 0) out << ':' << mark.line << ':' << mark.column;
  out << ": key '" << key_path << "': " << message;
  return out.str();
}

SourceMark ToSourceMark(const YAML::Mark& mark) {
  // yaml-cpp marks are 0-based; a null mark (node made by an override) has line -1.
  if (mark.is_null() || mark.line < 0) return {};
  return {mark.line + 1, mark.column + 1};
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const auto& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "an empty value";
  }
}

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void Fail(const ReadContext& context, const std::string& key_path, const YAML::Mark& mark,
          const std::string& message) {
  if (const OverrideOrigin* origin = OverrideFor(context, key_path)) {
    throw ScenarioError(FormatError(origin->label, {}, key_path, message));
  }
  throw ScenarioError(FormatError(context.file, ToSourceMark(mark), key_path, message));
}

void Fail(const ReadContext& context, const Field& field, const std::string& message) {
  Fail(context, field.path, field.mark, message);
}

void Require(const ReadContext& context, const Field& field, bool condition,
             const std::string& requirement) {
  if (condition) return;
  const std::string written = field.value.IsScalar() ? field.value.Scalar() : Describe(field.value);
  Fail(context, field, field.key + " " + requirement + ", got " + written);
}

Fields ReadMap(const ReadContext& context, const YAML::Node& node, const std::string& path,
               const std::vector<std::string>& allowed) {
  Fields fields;
  if (node.IsNull()) return fields;
  if (!node.IsMap()) Fail(context, path, node.Mark(), "expected a map, got " + Describe(node));
  const std::string prefix = path.empty() ? "" : path + ".";
  for (const auto& pair : node) {
    const YAML::Node& key = pair.first;
    if (!key.IsScalar())
      Fail(context, path, key.Mark(), "keys must be strings, got " + Describe(key));
    Field field{key.Scalar(), prefix + key.Scalar(), key.Mark(), pair.second};
    if (const Field* first = fields.Find(field.key)) {
      const int first_line = ToSourceMark(first->mark).line;
      Fail(context, field,
           "duplicate key (first written at line " + std::to_string(first_line) + ")");
    }
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), field.key) == allowed.end()) {
      Fail(context, field, "unknown key (allowed keys: " + JoinNames(allowed) + ")");
    }
    // An overridden key's mark would point at the file's (replaced) value, so it is not recorded.
    const SourceMark mark = ToSourceMark(field.mark);
    if (context.marks && mark.line > 0 && !OverrideFor(context, field.path)) {
      (*context.marks)[field.path] = mark;
    }
    fields.items.push_back(std::move(field));
  }
  return fields;
}

Fields ReadMap(const ReadContext& context, const Field& field,
               const std::vector<std::string>& allowed) {
  if (!field.value.IsNull() && !field.value.IsMap()) {
    Fail(context, field, "expected a map, got " + Describe(field.value));
  }
  return ReadMap(context, field.value, field.path, allowed);
}

double ReadDouble(const ReadContext& context, const Field& field) {
  RequireScalar(context, field, "a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(field.value, value)) {
    Fail(context, field, "expected a number, got " + Describe(field.value));
  }
  if (!std::isfinite(value))
    Fail(context, field, "expected a finite number, got " + Describe(field.value));
  return value;
}

int ReadInt(const ReadContext& context, const Field& field) {
  RequireScalar(context, field, "an integer");
  int value = 0;
  if (!YAML::convert<int>::decode(field.value, value)) {
    Fail(context, field, "expected an integer, got " + Describe(field.value));
  }
  return value;
}

uint64_t ReadUnsigned(const ReadContext& context, const Field& field) {
  RequireScalar(context, field, "a non-negative integer");
  uint64_t value = 0;
  long long signed_value = 0;
  if (YAML::convert<long long>::decode(field.value, signed_value) && signed_value < 0) {
    Fail(context, field, field.key + " must be >= 0, got " + field.value.Scalar());
  }
  if (!YAML::convert<uint64_t>::decode(field.value, value)) {
    Fail(context, field, "expected a non-negative integer, got " + Describe(field.value));
  }
  return value;
}

bool ReadBool(const ReadContext& context, const Field& field) {
  RequireScalar(context, field, "a boolean (true/false)");
  bool value = false;
  if (!YAML::convert<bool>::decode(field.value, value)) {
    Fail(context, field, "expected a boolean (true/false), got " + Describe(field.value));
  }
  return value;
}

std::string ReadString(const ReadContext& context, const Field& field) {
  RequireScalar(context, field, "a string");
  return field.value.Scalar();
}

std::vector<ListItem> ReadStringList(const ReadContext& context, const Field& field) {
  if (!field.value.IsSequence()) {
    Fail(context, field, "expected a list of strings, got " + Describe(field.value));
  }
  std::vector<ListItem> items;
  for (const auto& element : field.value) {
    if (!element.IsScalar()) {
      Fail(context, field.path, element.Mark(),
           "expected a list of strings, but an item is " + Describe(element));
    }
    items.push_back({element.Scalar(), element.Mark()});
  }
  return items;
}

}  // namespace jointsim::sim::detail

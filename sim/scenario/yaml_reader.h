#pragma once
// Typed, checked reading of a yaml-cpp tree for the scenario loader (private to sim/scenario).
// Every failure throws ScenarioError naming the origin (file line/column, or the --set override
// the value came from), the dotted key path and the offending value.

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario/scenario.h"

namespace jointsim::sim::detail {

/// A key path whose value came from `--set PATH=VALUE` rather than from the file.
struct OverrideOrigin {
  std::string path;   ///< dotted key path it sets
  std::string label;  ///< "--set PATH=VALUE", used instead of "FILE:LINE:COL"
};

struct ReadContext {
  std::string file;
  std::vector<OverrideOrigin> overrides;
  std::map<std::string, SourceMark>* marks = nullptr;  ///< filled with every key read
};

/// One key of a map: its name, full dotted path, where the key was written, and its value.
struct Field {
  std::string key;
  std::string path;
  YAML::Mark mark;
  YAML::Node value;
};

struct Fields {
  std::vector<Field> items;  ///< in file order
  const Field* Find(std::string_view key) const;
};

/// One element of a list of strings, with where it was written.
struct ListItem {
  std::string value;
  YAML::Mark mark;
};

/// "FILE:LINE:COL: key 'PATH': MESSAGE" (or "ORIGIN: key 'PATH': MESSAGE" when line is 0).
std::string FormatError(const std::string& origin, const SourceMark& mark,
                        const std::string& key_path, const std::string& message);
SourceMark ToSourceMark(const YAML::Mark& mark);
/// "a, b, c"
std::string JoinNames(const std::vector<std::string>& names);
/// How a node reads in a message: 'fast', a list, a map, an empty value.
std::string Describe(const YAML::Node& node);
/// Shortest round-trip-ish text for a number in a message (6 significant digits).
std::string FormatNumber(double value);

/// Throws ScenarioError about key_path at mark (or naming the override that set key_path).
[[noreturn]] void Fail(const ReadContext& context, const std::string& key_path,
                       const YAML::Mark& mark, const std::string& message);
[[noreturn]] void Fail(const ReadContext& context, const Field& field, const std::string& message);
/// Fails with "<field.key> <requirement>, got <value as written>" unless condition holds.
void Require(const ReadContext& context, const Field& field, bool condition,
             const std::string& requirement);

/// Reads a map node (null reads as an empty map). Rejects non-string and duplicate keys and,
/// when allowed is non-empty, keys not in it. Records each key's mark in context.marks.
Fields ReadMap(const ReadContext& context, const YAML::Node& node, const std::string& path,
               const std::vector<std::string>& allowed);
/// The same for a field's value; a value that is not a map is reported at the field's key.
Fields ReadMap(const ReadContext& context, const Field& field,
               const std::vector<std::string>& allowed);

double ReadDouble(const ReadContext& context, const Field& field);  ///< finite numbers only
int ReadInt(const ReadContext& context, const Field& field);
uint64_t ReadUnsigned(const ReadContext& context, const Field& field);
bool ReadBool(const ReadContext& context, const Field& field);
std::string ReadString(const ReadContext& context, const Field& field);
std::vector<ListItem> ReadStringList(const ReadContext& context, const Field& field);

/// Reads a name from table; anything else fails "unknown NOUN 'X' (allowed: a, b)".
template <typename Enum, size_t N>
Enum ReadEnum(const ReadContext& context, const Field& field,
              const std::array<EnumName<Enum>, N>& table, const std::string& noun = "value") {
  const std::string name = ReadString(context, field);
  if (const std::optional<Enum> value = ParseEnum(table, name)) return *value;
  Fail(context, field,
       "unknown " + noun + " '" + name + "' (allowed: " + JoinNames(EnumNames(table)) + ")");
}

}  // namespace jointsim::sim::detail

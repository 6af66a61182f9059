#pragma once
// The scenario's schema: one declarative field list per config struct (YAML key, member,
// range, names of enum values, sub-list, one-line doc with the unit). The same lists drive the
// YAML reader (schema_read.cpp), `--set` (it edits the YAML tree the reader then reads),
// `jointsim validate --print-config` and the generated docs/scenario_reference.md
// (schema_print.cpp). MakeSchema<T> fails to compile when a list misses a member of T.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sim/common/enum_names.h"

namespace jointsim::sim::detail {
struct ReadContext;
struct Field;
struct Fields;
}  // namespace jointsim::sim::detail

namespace jointsim::sim::schema {

/// The number of members of an aggregate: the most initialisers `T{...}` accepts.
struct AnyMember {
  template <typename T>
  operator T() const;  // never defined: only used in unevaluated requires-expressions
};
template <typename T, typename... Members>
constexpr size_t AggregateFieldCount() {
  if constexpr (requires { T{Members{}..., AnyMember{}}; }) {
    return AggregateFieldCount<T, Members..., AnyMember>();
  } else {
    return sizeof...(Members);
  }
}

/// The valid values of a number: an interval, optionally with one sentinel also allowed.
struct Range {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;
  bool has_sentinel = false;  ///< `sentinel` is valid too ("-1: chosen")
  double sentinel = -1.0;
  bool split = false;  ///< the lower and the upper bound are reported in separate messages
  std::string text;    ///< replaces the generated requirement ("must be a lane id >= 0, ...")

  bool Bounded() const { return lo > -kInf || hi < kInf; }
  bool Contains(double x) const;
  std::string Requirement() const;            ///< "must be in [0, 1]", for docs
  std::string Violation(double x) const;      ///< the requirement x breaks, for errors
  Range Text(std::string requirement) const;  ///< the same range, its requirement worded
  Range OrSentinel(double value) const;
};
Range Any();
Range Positive();                          ///< > 0
Range NonNegative();                       ///< >= 0
Range AtLeast(double lo);                  ///< >= lo
Range In(double lo, double hi);            ///< [lo, hi]
Range InOpenClosed(double lo, double hi);  ///< (lo, hi]

enum class FieldType {
  kNumber,    ///< double
  kInteger,   ///< int
  kUnsigned,  ///< uint64_t
  kBool,
  kString,
  kChoice,    ///< an enum, by its name table
  kSection,   ///< a sub-struct with its own list (inline: its keys at this level)
  kCustom,    ///< read and written by the field's own functions (lists)
  kInternal,  ///< not in YAML: the simulator sets it (counted, so the list stays complete)
};

struct Schema;

/// One member of a config struct. Members are reached through `address`, made from a
/// pointer-to-member by the factories below, so the type always matches `type`.
struct FieldSpec {
  std::string key;
  FieldType type = FieldType::kInternal;
  std::string doc;
  Range range;
  std::vector<std::string> names;  ///< kChoice: the enum's names, in the table's order
  std::string noun = "value";      ///< "unknown NOUN 'x' (allowed: ...)"
  /// kString: the value must be one of these (vehicle models, town presets).
  std::function<std::vector<std::string>()> known;
  const Schema* section = nullptr;
  bool inline_section = false;
  std::string type_name;  ///< kCustom: for the reference ("list of vehicle models")
  /// YAML text of a valid non-default value for the schema tests (derived when empty).
  std::string example;

  std::function<void*(void*)> address;
  std::function<int(const void*)> get_choice;  ///< index into names
  std::function<void(void*, int)> set_choice;
  std::function<void(const detail::ReadContext&, const detail::Field&, void*)> read;  ///< kCustom
  std::function<void(YAML::Emitter&, const void*)> write;                             ///< kCustom
  std::function<void(void*)> after_read;        ///< called on owner after the key was read
  std::function<bool(const void*)> is_printed;  ///< --print-config writes the key only if true

  const void* Address(const void* owner) const { return address(const_cast<void*>(owner)); }
  FieldSpec Example(std::string yaml) && {
    example = std::move(yaml);
    return std::move(*this);
  }
  FieldSpec Known(std::function<std::vector<std::string>()> names_of, std::string what) && {
    known = std::move(names_of);
    noun = std::move(what);
    return std::move(*this);
  }
};

/// Cross-field checks of a section, run after its keys are read (section: its own field).
using SectionCheck = std::function<void(const detail::ReadContext&, const detail::Field& section,
                                        const detail::Fields& fields, const void* owner)>;

struct Schema {
  std::string title;  ///< the struct, for the reference ("perception::RoiConfig")
  std::vector<FieldSpec> fields;
  SectionCheck check;
  /// A scalar written for the whole section is this key's value (`town: ring`).
  std::string shorthand_key;
  /// Called when the section is written at all, before its keys (`render:` turns it on).
  std::function<void(void*)> on_block;

  /// The YAML keys, inline sections expanded, in list order.
  std::vector<std::string> Keys() const;
};

template <typename T, size_t N>
Schema MakeSchema(std::string title, FieldSpec (&&fields)[N]) {
  static_assert(AggregateFieldCount<T>() == N,
                "the field list must have one entry per member of the struct (kInternal for "
                "members the simulator sets)");
  Schema schema;
  schema.title = std::move(title);
  for (auto& field : fields) schema.fields.push_back(std::move(field));
  return schema;
}

inline FieldSpec BaseField(std::string key, FieldType type, std::string doc, Range range = {}) {
  FieldSpec f;
  f.key = std::move(key);
  f.type = type;
  f.doc = std::move(doc);
  f.range = std::move(range);
  return f;
}

inline Schema WithCheck(Schema schema, SectionCheck check) {
  schema.check = std::move(check);
  return schema;
}

template <typename T, typename M>
std::function<void*(void*)> AddressOf(M T::*member) {
  return [member](void* owner) -> void* { return &(static_cast<T*>(owner)->*member); };
}

template <typename T>
FieldSpec Number(std::string key, double T::*member, Range range, std::string doc) {
  FieldSpec f = BaseField(std::move(key), FieldType::kNumber, std::move(doc), std::move(range));
  f.address = AddressOf(member);
  return f;
}
template <typename T>
FieldSpec Integer(std::string key, int T::*member, Range range, std::string doc) {
  FieldSpec f = BaseField(std::move(key), FieldType::kInteger, std::move(doc), std::move(range));
  f.address = AddressOf(member);
  return f;
}
template <typename T>
FieldSpec Unsigned(std::string key, uint64_t T::*member, std::string doc) {
  FieldSpec f = BaseField(std::move(key), FieldType::kUnsigned, std::move(doc));
  f.address = AddressOf(member);
  return f;
}
template <typename T>
FieldSpec Bool(std::string key, bool T::*member, std::string doc) {
  FieldSpec f = BaseField(std::move(key), FieldType::kBool, std::move(doc));
  f.address = AddressOf(member);
  return f;
}
template <typename T>
FieldSpec String(std::string key, std::string T::*member, std::string doc) {
  FieldSpec f = BaseField(std::move(key), FieldType::kString, std::move(doc));
  f.address = AddressOf(member);
  return f;
}
template <typename T, typename Enum, size_t N>
FieldSpec Choice(std::string key, Enum T::*member, const std::array<EnumName<Enum>, N>& table,
                 std::string doc, std::string noun = "value") {
  FieldSpec f = BaseField(std::move(key), FieldType::kChoice, std::move(doc));
  f.names = EnumNames(table);
  f.noun = std::move(noun);
  f.address = AddressOf(member);
  f.get_choice = [member, &table](const void* owner) {
    const Enum value = static_cast<const T*>(owner)->*member;
    for (size_t i = 0; i < N; ++i) {
      if (table[i].value == value) return static_cast<int>(i);
    }
    return 0;
  };
  f.set_choice = [member, &table](void* owner, int index) {
    static_cast<T*>(owner)->*member = table[static_cast<size_t>(index)].value;
  };
  return f;
}
template <typename T, typename S>
FieldSpec Section(std::string key, S T::*member, const Schema& schema, std::string doc) {
  FieldSpec f = BaseField(std::move(key), FieldType::kSection, std::move(doc));
  f.section = &schema;
  f.address = AddressOf(member);
  return f;
}
/// A sub-struct whose keys are written at this level (perception.pipeline, tracker.imm.noise).
template <typename T, typename S>
FieldSpec Inline(std::string name, S T::*member, const Schema& schema) {
  FieldSpec f = Section(std::move(name), member, schema, "");
  f.inline_section = true;
  return f;
}
template <typename T, typename M>
FieldSpec Internal(std::string name, M T::*member, std::string why) {
  FieldSpec f = BaseField(std::move(name), FieldType::kInternal, std::move(why));
  f.address = AddressOf(member);
  return f;
}
template <typename T, typename M>
FieldSpec Custom(std::string key, M T::*member, std::string type_name, std::string doc) {
  FieldSpec f = BaseField(std::move(key), FieldType::kCustom, std::move(doc));
  f.type_name = std::move(type_name);
  f.address = AddressOf(member);
  return f;
}

/// The lists (schema_*.cpp). ScenarioSchema() is the root; the others are its sections.
const Schema& ScenarioSchema();
const Schema& ActorSchema();
const Schema& EventSchema();
const Schema& PerceptionSchema();
const Schema& LidarSchema();
const Schema& WeatherSchema();       ///< lidar.weather
const Schema& MaterialsSchema();     ///< lidar.materials
const Schema& ReflectivitySchema();  ///< lidar.materials.reflectivity
const Schema& PlannerSchema();
const Schema& ControlSchema();
const Schema& RenderSchema();

/// Reads the section's keys onto owner (unknown keys fail with the allowed list), then runs
/// its check. section is the field holding the map (or, with a shorthand, a scalar).
void ReadSection(const detail::ReadContext& context, const detail::Field& section,
                 const Schema& schema, void* owner);
/// The same for a map node that is not a field's value (a list item, the document).
void ReadSection(const detail::ReadContext& context, const YAML::Node& node,
                 const std::string& path, const Schema& schema, void* owner);

/// Writes owner's fields as a YAML map (every field, defaults included).
void WriteSection(YAML::Emitter& out, const Schema& schema, const void* owner);
/// "a, b, c"
std::string JoinWith(const std::vector<std::string>& names, const std::string& separator);
/// A value as the reader reads it back exactly (shortest round-trip decimal).
std::string FormatDouble(double value);
/// The YAML text of one field's value.
std::string FieldValueText(const FieldSpec& field, const void* owner);

}  // namespace jointsim::sim::schema

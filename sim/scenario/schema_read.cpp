// Reading a section by its field list: every key checked against the list, each value against
// its type and range, then the section's cross-field check.

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/scenario/schema.h"
#include "sim/scenario/yaml_reader.h"

namespace jointsim::sim::schema {
namespace {

using detail::Fail;
using detail::Field;
using detail::Fields;
using detail::ReadContext;

/// Integral bounds print as integers ("16777216", not "1.67772e+07").
std::string FormatBound(double value) {
  if (std::abs(value) < 1e15 && value == std::floor(value)) {
    return std::to_string(static_cast<long long>(value));
  }
  return detail::FormatNumber(value);
}

std::string LowerText(const Range& r) {
  return std::string(r.lo_open ? "must be > " : "must be >= ") + FormatBound(r.lo);
}
std::string UpperText(const Range& r) {
  return std::string(r.hi_open ? "must be < " : "must be <= ") + FormatBound(r.hi);
}

void ReadValue(const ReadContext& context, const Field& field, const FieldSpec& spec, void* owner);

/// Reads the listed keys present in fields, in list order (inline sections at this level).
void ReadListed(const ReadContext& context, const Fields& fields, const Schema& schema,
                void* owner) {
  for (const FieldSpec& spec : schema.fields) {
    if (spec.type == FieldType::kInternal) continue;
    if (spec.inline_section) {
      ReadListed(context, fields, *spec.section, spec.address(owner));
      continue;
    }
    if (const Field* field = fields.Find(spec.key)) ReadValue(context, *field, spec, owner);
  }
}

/// Runs the checks of the section and of its inline sub-sections.
void RunChecks(const ReadContext& context, const Field& section, const Fields& fields,
               const Schema& schema, const void* owner) {
  for (const FieldSpec& spec : schema.fields) {
    if (spec.inline_section)
      RunChecks(context, section, fields, *spec.section, spec.Address(owner));
  }
  if (schema.check) schema.check(context, section, fields, owner);
}

void ReadString(const ReadContext& context, const Field& field, const FieldSpec& spec,
                std::string& value) {
  value = detail::ReadString(context, field);
  if (!spec.known) return;
  const std::vector<std::string> known = spec.known();
  if (std::find(known.begin(), known.end(), value) == known.end()) {
    Fail(context, field,
         "unknown " + spec.noun + " '" + value + "' (known: " + detail::JoinNames(known) + ")");
  }
}

void ReadValue(const ReadContext& context, const Field& field, const FieldSpec& spec, void* owner) {
  void* member = spec.address(owner);
  switch (spec.type) {
    case FieldType::kNumber: {
      const double value = detail::ReadDouble(context, field);
      detail::Require(context, field, spec.range.Contains(value), spec.range.Violation(value));
      *static_cast<double*>(member) = value;
      break;
    }
    case FieldType::kInteger: {
      const int value = detail::ReadInt(context, field);
      detail::Require(context, field, spec.range.Contains(value), spec.range.Violation(value));
      *static_cast<int*>(member) = value;
      break;
    }
    case FieldType::kUnsigned:
      *static_cast<uint64_t*>(member) = detail::ReadUnsigned(context, field);
      break;
    case FieldType::kBool:
      *static_cast<bool*>(member) = detail::ReadBool(context, field);
      break;
    case FieldType::kString:
      ReadString(context, field, spec, *static_cast<std::string*>(member));
      break;
    case FieldType::kChoice: {
      const std::string name = detail::ReadString(context, field);
      const auto found = std::find(spec.names.begin(), spec.names.end(), name);
      if (found == spec.names.end()) {
        Fail(context, field,
             "unknown " + spec.noun + " '" + name + "' (allowed: " + detail::JoinNames(spec.names) +
                 ")");
      }
      spec.set_choice(owner, static_cast<int>(found - spec.names.begin()));
      break;
    }
    case FieldType::kSection:
      ReadSection(context, field, *spec.section, member);
      break;
    case FieldType::kCustom:
      spec.read(context, field, owner);
      break;
    case FieldType::kInternal:
      break;
  }
  if (spec.after_read) spec.after_read(owner);
}

}  // namespace

bool Range::Contains(double x) const {
  if (has_sentinel && x == sentinel) return true;
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::Requirement() const {
  if (!text.empty()) return text;
  if (lo > -kInf && hi < kInf && !split) {
    return std::string("must be in ") + (lo_open ? "(" : "[") + FormatBound(lo) + ", " +
           FormatBound(hi) + (hi_open ? ")" : "]");
  }
  if (lo > -kInf && hi < kInf) return LowerText(*this) + " and " + UpperText(*this).substr(8);
  if (lo > -kInf) return LowerText(*this);
  if (hi < kInf) return UpperText(*this);
  return "";
}

std::string Range::Violation(double x) const {
  if (!split || !text.empty()) return Requirement();
  const bool above = lo_open ? x > lo : x >= lo;
  return above ? UpperText(*this) : LowerText(*this);
}

Range Range::Text(std::string requirement) const {
  Range r = *this;
  r.text = std::move(requirement);
  return r;
}

Range Range::OrSentinel(double value) const {
  Range r = *this;
  r.has_sentinel = true;
  r.sentinel = value;
  return r;
}

Range Any() { return {}; }
Range AtLeast(double lo) {
  Range r;
  r.lo = lo;
  return r;
}
Range In(double lo, double hi) {
  Range r = AtLeast(lo);
  r.hi = hi;
  return r;
}
Range InOpenClosed(double lo, double hi) {
  Range r = In(lo, hi);
  r.lo_open = true;
  return r;
}
Range Positive() { return InOpenClosed(0.0, Range::kInf); }
Range NonNegative() { return AtLeast(0.0); }

std::vector<std::string> Schema::Keys() const {
  std::vector<std::string> keys;
  for (const FieldSpec& spec : fields) {
    if (spec.type == FieldType::kInternal) continue;
    if (!spec.inline_section) {
      keys.push_back(spec.key);
      continue;
    }
    for (const std::string& key : spec.section->Keys()) keys.push_back(key);
  }
  return keys;
}

void ReadSection(const ReadContext& context, const Field& section, const Schema& schema,
                 void* owner) {
  if (schema.on_block) schema.on_block(owner);
  if (!schema.shorthand_key.empty() && section.value.IsScalar()) {
    // `town: ring`: the section's own key and mark stand for `town.preset`.
    for (const FieldSpec& spec : schema.fields) {
      if (spec.key != schema.shorthand_key) continue;
      ReadValue(context, section, spec, owner);
      if (context.marks && context.marks->count(section.path)) {
        (*context.marks)[section.path + "." + spec.key] = context.marks->at(section.path);
      }
    }
    return;
  }
  const Fields fields = detail::ReadMap(context, section, schema.Keys());
  ReadListed(context, fields, schema, owner);
  RunChecks(context, section, fields, schema, owner);
}

void ReadSection(const ReadContext& context, const YAML::Node& node, const std::string& path,
                 const Schema& schema, void* owner) {
  const Fields fields = detail::ReadMap(context, node, path, schema.Keys());
  ReadListed(context, fields, schema, owner);
  const Field section{path, path, node.Mark(), node};
  RunChecks(context, section, fields, schema, owner);
}

}  // namespace jointsim::sim::schema

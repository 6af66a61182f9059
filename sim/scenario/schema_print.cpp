// Writing by the field lists: the resolved scenario as YAML (`jointsim validate --print-config`,
// read back to the same scenario) and the reference of every key (docs/scenario_reference.md).

#include <charconv>
#include <sstream>

#include "sim/scenario/scenario.h"
#include "sim/scenario/schema.h"

namespace jointsim::sim::schema {
namespace {

void WriteFields(YAML::Emitter& out, const Schema& schema, const void* owner);

void WriteValue(YAML::Emitter& out, const FieldSpec& field, const void* owner) {
  const void* member = field.Address(owner);
  switch (field.type) {
    case FieldType::kNumber:
      out << FormatDouble(*static_cast<const double*>(member));
      break;
    case FieldType::kInteger:
      out << std::to_string(*static_cast<const int*>(member));
      break;
    case FieldType::kUnsigned:
      out << std::to_string(*static_cast<const uint64_t*>(member));
      break;
    case FieldType::kBool:
      out << *static_cast<const bool*>(member);
      break;
    case FieldType::kString:
      out << YAML::DoubleQuoted << *static_cast<const std::string*>(member);
      break;
    case FieldType::kChoice:
      out << field.names[static_cast<size_t>(field.get_choice(owner))];
      break;
    case FieldType::kSection:
      WriteSection(out, *field.section, member);
      break;
    case FieldType::kCustom:
      field.write(out, owner);
      break;
    case FieldType::kInternal:
      break;
  }
}

void WriteFields(YAML::Emitter& out, const Schema& schema, const void* owner) {
  for (const FieldSpec& field : schema.fields) {
    if (field.type == FieldType::kInternal) continue;
    if (field.is_printed && !field.is_printed(owner)) continue;
    if (field.inline_section) {
      WriteFields(out, *field.section, field.Address(owner));
      continue;
    }
    out << YAML::Key << field.key << YAML::Value;
    WriteValue(out, field, owner);
  }
}

std::string TypeName(const FieldSpec& field) {
  switch (field.type) {
    case FieldType::kNumber:
      return "number";
    case FieldType::kInteger:
      return "integer";
    case FieldType::kUnsigned:
      return "unsigned integer";
    case FieldType::kBool:
      return "boolean";
    case FieldType::kString:
      return "string";
    case FieldType::kChoice:
      return "one of: " + JoinWith(field.names, ", ");
    case FieldType::kSection:
      return "map";
    case FieldType::kCustom:
      return field.type_name;
    case FieldType::kInternal:
      return "";
  }
  return "";
}

std::string ValidValues(const FieldSpec& field) {
  if (field.type == FieldType::kString && field.known) {
    return "known: " + JoinWith(field.known(), ", ");
  }
  std::string requirement = field.range.Requirement();
  if (requirement.rfind("must be ", 0) == 0) requirement = requirement.substr(8);
  return requirement;
}

struct SubSection {
  std::string path;
  const Schema* schema;
  const void* defaults;
};

struct Page {
  std::ostringstream text;
};

void Document(Page& page, const std::string& path, const Schema& schema, const void* defaults);

/// The table rows of schema's fields (inline sections expanded), sub-sections queued.
void Rows(Page& page, const std::string& path, const Schema& schema, const void* defaults,
          std::vector<SubSection>& sections, std::vector<const FieldSpec*>& internal) {
  for (const FieldSpec& field : schema.fields) {
    if (field.type == FieldType::kInternal) {
      internal.push_back(&field);
      continue;
    }
    if (field.inline_section) {
      Rows(page, path, *field.section, field.Address(defaults), sections, internal);
      continue;
    }
    const std::string key_path = path.empty() ? field.key : path + "." + field.key;
    page.text << "| `" << field.key << "` | " << TypeName(field) << " | ";
    if (field.type == FieldType::kSection) {
      sections.push_back({key_path, field.section, field.Address(defaults)});
      page.text << "see [`" << key_path << "`](#" << key_path << ")";
    } else {
      page.text << "`" << FieldValueText(field, defaults) << "`";
    }
    page.text << " | " << ValidValues(field) << " | " << field.doc << " |\n";
  }
}

void Document(Page& page, const std::string& path, const Schema& schema, const void* defaults) {
  page.text << "\n## " << (path.empty() ? "top level" : path) << "\n\n";
  if (!path.empty()) page.text << "<a id=\"" << path << "\"></a>";
  page.text << "`" << schema.title << "`\n\n";
  page.text << "| key | type | default | valid values | description |\n";
  page.text << "|---|---|---|---|---|\n";
  std::vector<SubSection> sections;
  std::vector<const FieldSpec*> internal;
  Rows(page, path, schema, defaults, sections, internal);
  if (!internal.empty()) {
    page.text << "\nSet by the simulator, not read from YAML:";
    for (const FieldSpec* field : internal) {
      page.text << " `" << field->key << "` (" << field->doc << ")"
                << (field == internal.back() ? "." : ";");
    }
    page.text << "\n";
  }
  for (const SubSection& sub : sections) Document(page, sub.path, *sub.schema, sub.defaults);
}

}  // namespace

std::string JoinWith(const std::vector<std::string>& names, const std::string& separator) {
  std::string joined;
  for (const auto& name : names) joined += (joined.empty() ? "" : separator) + name;
  return joined;
}

std::string FormatDouble(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

void WriteSection(YAML::Emitter& out, const Schema& schema, const void* owner) {
  out << YAML::BeginMap;
  WriteFields(out, schema, owner);
  out << YAML::EndMap;
}

std::string FieldValueText(const FieldSpec& field, const void* owner) {
  YAML::Emitter out;
  out << YAML::Flow;
  WriteValue(out, field, owner);
  return out.c_str();
}

}  // namespace jointsim::sim::schema

namespace jointsim::sim {

std::string ScenarioToYaml(const Scenario& scenario) {
  YAML::Emitter out;
  schema::WriteSection(out, schema::ScenarioSchema(), &scenario);
  return std::string(out.c_str()) + "\n";
}

std::string ScenarioReference() {
  schema::Page page;
  page.text
      << "# Scenario reference\n\n"
         "Generated by `jointsim validate --print-reference` from the field lists in "
         "sim/scenario/schema_*.cpp; do not edit (the test `ScenarioReference.DocsFileIsUpToDate` "
         "fails when this file is out of date).\n\n"
         "Every key is optional except `name`; unknown keys are errors. "
         "`--set key.path=value` sets any key below (the value is YAML). "
         "`jointsim validate FILE --print-config` prints a scenario with every default "
         "filled in.\n";
  const Scenario defaults;
  schema::Document(page, "", schema::ScenarioSchema(), &defaults);
  const ActorConfig actor;
  schema::Document(page, "actors[]", schema::ActorSchema(), &actor);
  const EventConfig event;
  schema::Document(page, "events[]", schema::EventSchema(), &event);
  return page.text.str();
}

}  // namespace jointsim::sim

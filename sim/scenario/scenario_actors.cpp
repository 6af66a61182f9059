// `actors` (scripted vehicles) and `events` (changes of their behaviour): lists of maps, each
// item read by its field list (ActorSchema, EventSchema in schema_scenario.cpp), then the
// rules that tie an item's keys together; paths are written "actors.0.speed_mps".

#include <algorithm>

#include "sim/scenario/scenario_internal.h"
#include "sim/scenario/schema.h"

namespace jointsim::sim::detail {
namespace {

void RequireList(const ReadContext& context, const Field& field) {
  if (!field.value.IsSequence() && !field.value.IsNull()) {
    Fail(context, field, "expected a list of maps, got " + Describe(field.value));
  }
}

ActorConfig ReadActor(const ReadContext& context, const Field& list, size_t index) {
  const std::string path = list.path + "." + std::to_string(index);
  const YAML::Node node = list.value[index];
  ActorConfig actor;
  schema::ReadSection(context, node, path, schema::ActorSchema(), &actor);
  actor.line = ToSourceMark(node.Mark()).line;
  const Fields fields = ReadMap(context, node, path, {});
  const Field* name = fields.Find("name");
  if (!name) Fail(context, path, node.Mark(), "an actor needs a name");
  if (actor.name.empty()) Fail(context, *name, "name must not be empty");
  if ((actor.lane >= 0) == (actor.ahead_of_ego_m >= 0.0)) {
    Fail(context, path, node.Mark(), "an actor needs exactly one of ahead_of_ego_m and lane");
  }
  return actor;
}

EventConfig ReadEvent(const ReadContext& context, const Field& list, size_t index,
                      const std::vector<ActorConfig>& actors) {
  const std::string path = list.path + "." + std::to_string(index);
  const YAML::Node node = list.value[index];
  EventConfig event;
  schema::ReadSection(context, node, path, schema::EventSchema(), &event);
  event.line = ToSourceMark(node.Mark()).line;
  const Fields fields = ReadMap(context, node, path, {});
  const Field* actor = fields.Find("actor");
  if (!fields.Find("at_s") || !actor || !fields.Find("action"))
    Fail(context, path, node.Mark(), "an event needs at_s, actor and action");
  const bool known = std::any_of(actors.begin(), actors.end(),
                                 [&](const ActorConfig& a) { return a.name == event.actor; });
  if (!known) Fail(context, *actor, "no actor named '" + event.actor + "'");
  if (event.action == EventAction::kSetSpeed && !fields.Find("speed_mps")) {
    Fail(context, path, node.Mark(), "set_speed needs speed_mps");
  }
  return event;
}

template <typename Item>
void WriteItems(YAML::Emitter& out, const std::vector<Item>& items, const schema::Schema& s) {
  out << YAML::BeginSeq;
  for (const Item& item : items) {
    out << YAML::Flow;
    schema::WriteSection(out, s, &item);
  }
  out << YAML::EndSeq;
}

}  // namespace

void ReadActorList(const ReadContext& context, const Field& field, void* scenario) {
  RequireList(context, field);
  auto& actors = static_cast<Scenario*>(scenario)->actors;
  actors.clear();
  for (size_t i = 0; i < field.value.size(); ++i) {
    ActorConfig actor = ReadActor(context, field, i);
    for (const auto& other : actors) {
      if (other.name == actor.name) {
        Fail(context, field.path + "." + std::to_string(i), field.value[i].Mark(),
             "two actors named '" + actor.name + "'");
      }
    }
    actors.push_back(actor);
  }
}

void ReadEventList(const ReadContext& context, const Field& field, void* scenario) {
  RequireList(context, field);
  auto& s = *static_cast<Scenario*>(scenario);
  s.events.clear();
  for (size_t i = 0; i < field.value.size(); ++i)
    s.events.push_back(ReadEvent(context, field, i, s.actors));
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const EventConfig& a, const EventConfig& b) { return a.at_s < b.at_s; });
}

void WriteActorList(YAML::Emitter& out, const void* scenario) {
  WriteItems(out, static_cast<const Scenario*>(scenario)->actors, schema::ActorSchema());
}

void WriteEventList(YAML::Emitter& out, const void* scenario) {
  WriteItems(out, static_cast<const Scenario*>(scenario)->events, schema::EventSchema());
}

}  // namespace jointsim::sim::detail

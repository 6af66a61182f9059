// Readers for `actors` (scripted vehicles) and `events` (changes of their behaviour): lists of
// maps, each item's keys checked like any section's, paths written "actors.0.speed_mps".

#include <algorithm>

#include "sim/scenario/scenario_internal.h"
#include "sim/vehicle/vehicle_model.h"

namespace jointsim::sim::detail {
namespace {

const std::vector<std::string> kActorKeys = {"name", "model", "ahead_of_ego_m", "side",
                                             "lane", "s_m",   "speed_mps",      "ignore_junctions"};
const std::vector<std::string> kEventKeys = {"at_s",       "actor",      "action", "speed_mps",
                                             "accel_mps2", "decel_mps2", "side",   "duration_s"};

void RequireList(const ReadContext& context, const Field& field) {
  if (!field.value.IsSequence() && !field.value.IsNull()) {
    Fail(context, field, "expected a list of maps, got " + Describe(field.value));
  }
}

double ReadNonNegative(const ReadContext& context, const Field& f) {
  const double value = ReadDouble(context, f);
  Require(context, f, value >= 0.0, "must be >= 0");
  return value;
}

ActorConfig ReadActor(const ReadContext& context, const Field& list, size_t index) {
  const std::string path = list.path + "." + std::to_string(index);
  const YAML::Node node = list.value[index];
  const Fields fields = ReadMap(context, node, path, kActorKeys);
  ActorConfig actor;
  actor.line = ToSourceMark(node.Mark()).line;
  const Field* name = fields.Find("name");
  if (!name) Fail(context, path, node.Mark(), "an actor needs a name");
  actor.name = ReadString(context, *name);
  if (actor.name.empty()) Fail(context, *name, "name must not be empty");
  if (const Field* f = fields.Find("model")) {
    actor.model = ReadString(context, *f);
    if (!FindVehicleModel(actor.model))
      Fail(context, *f, "unknown vehicle model '" + actor.model + "'");
  }
  if (const Field* f = fields.Find("ahead_of_ego_m"))
    actor.ahead_of_ego_m = ReadNonNegative(context, *f);
  if (const Field* f = fields.Find("side")) actor.side = ReadEnum(context, *f, kLaneSideNames);
  if (const Field* f = fields.Find("lane")) {
    actor.lane = ReadInt(context, *f);
    Require(context, *f, actor.lane >= 0, "must be a lane id >= 0");
  }
  if (const Field* f = fields.Find("s_m")) actor.s_m = ReadNonNegative(context, *f);
  if (const Field* f = fields.Find("speed_mps")) actor.speed_mps = ReadNonNegative(context, *f);
  if (const Field* f = fields.Find("ignore_junctions"))
    actor.ignore_junctions = ReadBool(context, *f);
  if ((actor.lane >= 0) == (actor.ahead_of_ego_m >= 0.0)) {
    Fail(context, path, node.Mark(), "an actor needs exactly one of ahead_of_ego_m and lane");
  }
  return actor;
}

EventConfig ReadEvent(const ReadContext& context, const Field& list, size_t index,
                      const std::vector<ActorConfig>& actors) {
  const std::string path = list.path + "." + std::to_string(index);
  const YAML::Node node = list.value[index];
  const Fields fields = ReadMap(context, node, path, kEventKeys);
  EventConfig event;
  event.line = ToSourceMark(node.Mark()).line;
  const Field* at = fields.Find("at_s");
  const Field* actor = fields.Find("actor");
  const Field* action = fields.Find("action");
  if (!at || !actor || !action)
    Fail(context, path, node.Mark(), "an event needs at_s, actor and action");
  event.at_s = ReadNonNegative(context, *at);
  event.actor = ReadString(context, *actor);
  const bool known = std::any_of(actors.begin(), actors.end(),
                                 [&](const ActorConfig& a) { return a.name == event.actor; });
  if (!known) Fail(context, *actor, "no actor named '" + event.actor + "'");
  event.action = ReadEnum(context, *action, kEventActionNames);
  if (const Field* f = fields.Find("speed_mps")) event.speed_mps = ReadNonNegative(context, *f);
  if (const Field* f = fields.Find("accel_mps2")) {
    event.accel_mps2 = ReadDouble(context, *f);
    Require(context, *f, event.accel_mps2 > 0.0 && event.accel_mps2 <= 10.0, "must be in (0, 10]");
  }
  if (const Field* f = fields.Find("decel_mps2")) {
    event.decel_mps2 = ReadDouble(context, *f);
    Require(context, *f, event.decel_mps2 > 0.0 && event.decel_mps2 <= 10.0, "must be in (0, 10]");
  }
  if (const Field* f = fields.Find("side"))
    event.side = ReadEnum(context, *f, kLaneChangeSideNames);
  if (const Field* f = fields.Find("duration_s")) {
    event.duration_s = ReadDouble(context, *f);
    Require(context, *f, event.duration_s > 0.0, "must be > 0");
  }
  if (event.action == EventAction::kSetSpeed && !fields.Find("speed_mps")) {
    Fail(context, path, node.Mark(), "set_speed needs speed_mps");
  }
  return event;
}

}  // namespace

void ReadActors(const ReadContext& context, const Field& field, std::vector<ActorConfig>& actors) {
  RequireList(context, field);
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

void ReadEvents(const ReadContext& context, const Field& field,
                const std::vector<ActorConfig>& actors, std::vector<EventConfig>& events) {
  RequireList(context, field);
  for (size_t i = 0; i < field.value.size(); ++i)
    events.push_back(ReadEvent(context, field, i, actors));
  std::stable_sort(events.begin(), events.end(),
                   [](const EventConfig& a, const EventConfig& b) { return a.at_s < b.at_s; });
}

}  // namespace jointsim::sim::detail

#include <algorithm>

#include "sim/scenario/scenario_internal.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_model.h"

namespace jointsim::sim::detail {
namespace {

const std::vector<std::string> kTopKeys = {
    "name",   "seed",       "duration_s", "dt_s",    "town",    "traffic", "ego",    "actors",
    "events", "perception", "lidar",      "planner", "control", "render",  "output", "expect"};
/// Keys DESIGN.md defines whose modules are not in this build: rejected, never ignored.
const std::vector<std::string> kUnsupportedKeys = {};
const std::vector<std::string> kTrafficKeys = {
    "vehicles", "models", "speed_factor_min", "speed_factor_max", "spawn_gap_m", "idm"};
const std::vector<std::string> kIdmKeys = {"time_headway_s", "min_gap_m", "max_accel_mps2",
                                           "comfort_decel_mps2", "exponent"};
const std::vector<std::string> kEgoKeys = {
    "model",        "driver",    "spawn_lane", "spawn_s_m", "initial_speed_mps",
    "speed_factor", "goal_lane", "goal_s_m"};
const std::vector<std::string> kOutputKeys = {"dir", "trace"};
const std::vector<std::string> kBoundKeys = {"min", "max"};

constexpr int kMaxTrafficVehicles = 1000;
constexpr double kMaxSpeedFactor = 2.0;
/// Centre distance below which spawned vehicles could overlap: the truck is 7.4 m long.
constexpr double kMinSpawnGapM = 8.0;

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::string> VehicleModelNames() {
  std::vector<std::string> names;
  for (const auto& model : VehicleModels()) names.push_back(model.name);
  return names;
}

void CheckVehicleModel(const ReadContext& context, const std::string& key_path,
                       const YAML::Mark& mark, const std::string& name) {
  if (FindVehicleModel(name)) return;
  Fail(context, key_path, mark,
       "unknown vehicle model '" + name + "' (known: " + JoinNames(VehicleModelNames()) + ")");
}

double ReadSpeedFactor(const ReadContext& context, const Field& field) {
  const double factor = ReadDouble(context, field);
  Require(context, field, factor > 0.0 && factor <= kMaxSpeedFactor, "must be in (0, 2]");
  return factor;
}

void ReadName(const ReadContext& context, const Fields& top, Scenario& scenario) {
  const Field* field = top.Find("name");
  if (!field) {
    Fail(context, "name", YAML::Mark::null_mark(),
         "is required (it names the run and its output directory)");
  }
  scenario.name = ReadString(context, *field);
  if (scenario.name.empty()) Fail(context, *field, "name must not be empty");
  Require(
      context, *field,
      scenario.name.find('/') == std::string::npos && scenario.name != "." && scenario.name != "..",
      "must be a plain directory name (no '/', not '.' or '..')");
}

void ReadTiming(const ReadContext& context, const Fields& top, Scenario& scenario) {
  if (const Field* f = top.Find("seed")) scenario.seed = ReadUnsigned(context, *f);
  if (const Field* f = top.Find("duration_s")) {
    scenario.duration_s = ReadDouble(context, *f);
    Require(context, *f, scenario.duration_s >= 0.0, "must be >= 0");
  }
  if (const Field* f = top.Find("dt_s")) {
    scenario.dt_s = ReadDouble(context, *f);
    Require(context, *f, scenario.dt_s > 0.0, "must be > 0");
    Require(context, *f, scenario.dt_s <= 1.0, "must be <= 1");
  }
}

/// `town: NAME` is short for `town: {preset: NAME}`.
void ReadTown(const ReadContext& context, const Field& field, TownConfig& town) {
  Field preset = field;
  if (!field.value.IsScalar()) {
    const Fields fields = ReadMap(context, field, {"preset"});
    const Field* found = fields.Find("preset");
    if (!found) return;
    preset = *found;
  } else if (context.marks && context.marks->count("town")) {
    (*context.marks)["town.preset"] = context.marks->at("town");
  }
  town.preset = ReadString(context, preset);
  if (!Contains(TownPresetNames(), town.preset)) {
    Fail(context, preset,
         "unknown town preset '" + town.preset + "' (known: " + JoinNames(TownPresetNames()) + ")");
  }
}

void ReadIdm(const ReadContext& context, const Field& field, IdmConfig& idm) {
  const Fields fields = ReadMap(context, field, kIdmKeys);
  double* const targets[] = {&idm.time_headway_s, &idm.min_gap_m, &idm.max_accel_mps2,
                             &idm.comfort_decel_mps2, &idm.exponent};
  for (size_t i = 0; i < kIdmKeys.size(); ++i) {
    const Field* f = fields.Find(kIdmKeys[i]);
    if (!f) continue;
    *targets[i] = ReadDouble(context, *f);
    Require(context, *f, *targets[i] > 0.0, "must be > 0");
  }
}

void ReadTrafficModels(const ReadContext& context, const Field& field, TrafficConfig& traffic) {
  const std::vector<ListItem> items = ReadStringList(context, field);
  if (items.empty()) Fail(context, field, "models must list at least one vehicle model");
  traffic.models.clear();
  for (const auto& item : items) {
    CheckVehicleModel(context, field.path, item.mark, item.value);
    traffic.models.push_back(item.value);
  }
}

void CheckSpeedFactorOrder(const ReadContext& context, const Field* min, const Field* max,
                           const TrafficConfig& traffic) {
  if (traffic.speed_factor_min <= traffic.speed_factor_max) return;
  Fail(context, max ? *max : *min,
       "speed_factor_min (" + FormatNumber(traffic.speed_factor_min) +
           ") must be <= speed_factor_max (" + FormatNumber(traffic.speed_factor_max) + ")");
}

void ReadTraffic(const ReadContext& context, const Field& field, TrafficConfig& traffic) {
  const Fields fields = ReadMap(context, field, kTrafficKeys);
  if (const Field* f = fields.Find("vehicles")) {
    traffic.vehicles = ReadInt(context, *f);
    Require(context, *f, traffic.vehicles >= 0, "must be >= 0");
    Require(context, *f, traffic.vehicles <= kMaxTrafficVehicles, "must be <= 1000");
  }
  if (const Field* f = fields.Find("models")) ReadTrafficModels(context, *f, traffic);
  const Field* min = fields.Find("speed_factor_min");
  const Field* max = fields.Find("speed_factor_max");
  if (min) traffic.speed_factor_min = ReadSpeedFactor(context, *min);
  if (max) traffic.speed_factor_max = ReadSpeedFactor(context, *max);
  if (min || max) CheckSpeedFactorOrder(context, min, max, traffic);
  if (const Field* f = fields.Find("spawn_gap_m")) {
    traffic.spawn_gap_m = ReadDouble(context, *f);
    Require(context, *f, traffic.spawn_gap_m >= kMinSpawnGapM,
            "must be >= 8 (vehicles would overlap: trucks are 7.4 m long)");
  }
  if (const Field* f = fields.Find("idm")) ReadIdm(context, *f, traffic.idm);
}

void ReadEgoSpawn(const ReadContext& context, const Fields& fields, EgoConfig& ego) {
  if (const Field* f = fields.Find("spawn_lane")) {
    ego.spawn_lane = ReadInt(context, *f);
    Require(context, *f, ego.spawn_lane >= -1, "must be a lane id >= 0, or -1 (chosen)");
  }
  if (const Field* f = fields.Find("spawn_s_m")) {
    ego.spawn_s_m = ReadDouble(context, *f);
    Require(context, *f, ego.spawn_s_m >= 0.0 || ego.spawn_s_m == -1.0,
            "must be >= 0, or -1 (chosen)");
  }
}

void ReadEgo(const ReadContext& context, const Field& field, EgoConfig& ego) {
  const Fields fields = ReadMap(context, field, kEgoKeys);
  if (const Field* f = fields.Find("model")) {
    ego.model = ReadString(context, *f);
    CheckVehicleModel(context, f->path, f->mark, ego.model);
  }
  if (const Field* f = fields.Find("driver")) {
    ego.driver = ReadEnum(context, *f, kEgoDriverNames, "driver");
  }
  ReadEgoSpawn(context, fields, ego);
  if (const Field* f = fields.Find("initial_speed_mps")) {
    ego.initial_speed_mps = ReadDouble(context, *f);
    Require(context, *f, ego.initial_speed_mps >= 0.0, "must be >= 0");
  }
  if (const Field* f = fields.Find("speed_factor")) ego.speed_factor = ReadSpeedFactor(context, *f);
  if (const Field* f = fields.Find("goal_lane")) {
    ego.goal_lane = ReadInt(context, *f);
    Require(context, *f, ego.goal_lane >= -1, "must be a lane id >= 0, or -1 (random goals)");
  }
  if (const Field* f = fields.Find("goal_s_m")) {
    ego.goal_s_m = ReadDouble(context, *f);
    Require(context, *f, ego.goal_s_m >= 0.0 || ego.goal_s_m == -1.0,
            "must be >= 0, or -1 (the lane's middle)");
  }
}

void ReadOutput(const ReadContext& context, const Field& field, OutputConfig& output) {
  const Fields fields = ReadMap(context, field, kOutputKeys);
  if (const Field* f = fields.Find("dir")) output.dir = ReadString(context, *f);
  if (const Field* f = fields.Find("trace")) output.trace = ReadBool(context, *f);
}

ExpectBound ReadExpectEntry(const ReadContext& context, const Field& entry) {
  if (entry.key.empty()) Fail(context, entry, "the metric name must not be empty");
  const Fields fields = ReadMap(context, entry, kBoundKeys);
  ExpectBound bound;
  bound.metric = entry.key;
  bound.line = ToSourceMark(entry.mark).line;
  const Field* min = fields.Find("min");
  const Field* max = fields.Find("max");
  if (!min && !max) Fail(context, entry, "an expect entry needs min and/or max");
  if (min) bound.min = ReadDouble(context, *min);
  if (max) bound.max = ReadDouble(context, *max);
  if (min && max && *bound.min > *bound.max) {
    Fail(
        context, *max,
        "min (" + FormatNumber(*bound.min) + ") must be <= max (" + FormatNumber(*bound.max) + ")");
  }
  return bound;
}

void ReadExpect(const ReadContext& context, const Field& field, std::vector<ExpectBound>& expect) {
  const Fields entries = ReadMap(context, field, {});
  expect.clear();
  for (const auto& entry : entries.items) expect.push_back(ReadExpectEntry(context, entry));
}

}  // namespace

void ReadScenario(const ReadContext& context, const YAML::Node& root, Scenario& scenario) {
  const Fields top = ReadMap(context, root, "", kTopKeys);
  for (const auto& field : top.items) {
    if (Contains(kUnsupportedKeys, field.key)) {
      Fail(context, field, "is not supported by this build yet");
    }
  }
  ReadName(context, top, scenario);
  ReadTiming(context, top, scenario);
  if (const Field* f = top.Find("town")) ReadTown(context, *f, scenario.town);
  if (const Field* f = top.Find("traffic")) ReadTraffic(context, *f, scenario.traffic);
  if (const Field* f = top.Find("ego")) ReadEgo(context, *f, scenario.ego);
  if (const Field* f = top.Find("actors")) ReadActors(context, *f, scenario.actors);
  if (const Field* f = top.Find("events"))
    ReadEvents(context, *f, scenario.actors, scenario.events);
  if (const Field* f = top.Find("perception")) ReadPerception(context, *f, scenario.perception);
  if (const Field* f = top.Find("lidar")) {
    ReadLidar(context, *f, scenario.lidar);
    scenario.lidar_block = true;
  }
  if (const Field* f = top.Find("planner")) ReadPlanner(context, *f, scenario.planner);
  if (const Field* f = top.Find("control")) ReadControl(context, *f, scenario.control);
  if (const Field* f = top.Find("render")) ReadRender(context, *f, scenario.render);
  if (const Field* f = top.Find("output")) ReadOutput(context, *f, scenario.output);
  if (const Field* f = top.Find("expect")) ReadExpect(context, *f, scenario.expect);
}

}  // namespace jointsim::sim::detail

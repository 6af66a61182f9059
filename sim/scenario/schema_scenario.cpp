// Field lists of the scenario itself: the top-level keys, town, traffic (IDM), ego, actors,
// events and output. `actors`, `events` and `expect` are lists read by scenario_actors.cpp and
// scenario_sections.cpp; everything else is read by its list alone.

#include <algorithm>

#include "sim/scenario/scenario_internal.h"
#include "sim/scenario/schema.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_model.h"

namespace jointsim::sim::schema {
namespace {

using detail::Fail;
using detail::Field;
using detail::Fields;
using detail::ReadContext;

std::vector<std::string> VehicleModelNames() {
  std::vector<std::string> names;
  for (const auto& model : VehicleModels()) names.push_back(model.name);
  return names;
}

/// Any speed of the scenario: at most ScenarioLimits::kMaxSpeedMps.
Range SpeedRange() {
  return In(0, ScenarioLimits::kMaxSpeedMps)
      .Text("must be in [0, 70] m/s (the scenario limit: 252 km/h, above every vehicle model)");
}

/// A speed written for a vehicle (key among fields) must be within its model's top speed.
void CheckModelSpeed(const ReadContext& context, const Fields& fields, const std::string& key,
                     const std::string& model_name, double speed_mps) {
  const Field* field = fields.Find(key);
  const VehicleModel* model = FindVehicleModel(model_name);
  if (!field || !model || speed_mps <= model->max_speed_mps) return;
  Fail(context, *field,
       key + " " + detail::FormatNumber(speed_mps) + " m/s is beyond what the " + model_name +
           " model can do (top speed " + detail::FormatNumber(model->max_speed_mps) + " m/s)");
}

void CheckEgoSpeed(const ReadContext& context, const Field&, const Fields& fields,
                   const void* owner) {
  const auto& ego = *static_cast<const EgoConfig*>(owner);
  CheckModelSpeed(context, fields, "initial_speed_mps", ego.model, ego.initial_speed_mps);
}

void CheckActorSpeed(const ReadContext& context, const Field&, const Fields& fields,
                     const void* owner) {
  const auto& actor = *static_cast<const ActorConfig*>(owner);
  CheckModelSpeed(context, fields, "speed_mps", actor.model, actor.speed_mps);
}

const Schema& LightTimingSchema() {
  using L = LightTimingConfig;
  static const Schema schema =
      MakeSchema<L>("LightTimingConfig",
                    {Number("green_s", &L::green_s, Positive(), "green of each phase, s"),
                     Number("yellow_s", &L::yellow_s, NonNegative(), "yellow after the green, s"),
                     Number("all_red_s", &L::all_red_s, NonNegative(),
                            "all red between phases (the junction clears), s")});
  return schema;
}

void CheckTownSource(const ReadContext& context, const Field&, const Fields& fields,
                     const void* owner) {
  const Field* preset = fields.Find("preset");
  const Field* map = fields.Find("opendrive");
  if (preset && map && !static_cast<const TownConfig*>(owner)->opendrive.empty())
    Fail(context, *preset, "give preset or opendrive, not both");
}

const Schema& TownSchema() {
  using T = TownConfig;
  static const Schema schema = [] {
    Schema s = WithCheck(
        MakeSchema<T>(
            "TownConfig",
            {String("preset", &T::preset, "procedural town preset")
                 .Known(TownPresetNames, "town preset")
                 .Example("ring"),
             String("opendrive", &T::opendrive,
                    "OpenDRIVE map (.xodr) instead of the preset: absolute, or relative to the "
                    "repository root")
                 .Example("assets/maps/curves.xodr"),
             Number("sampling_m", &T::sampling_m, In(0.05, 10),
                    "OpenDRIVE: largest step between lane samples along s, m (chord error "
                    "<= 2 cm in any case)"),
             Number("default_speed_mps", &T::default_speed_mps,
                    InOpenClosed(0, ScenarioLimits::kMaxSpeedMps),
                    "OpenDRIVE: posted limit of lanes without a speed record, m/s"),
             Section("lights", &T::lights, LightTimingSchema(),
                     "OpenDRIVE: fixed-time cycle of the signals")}),
        CheckTownSource);
    s.shorthand_key = "preset";
    s.fields.front().is_printed = [](const void* owner) {  // the preset is unused with a map
      return static_cast<const TownConfig*>(owner)->opendrive.empty();
    };
    return s;
  }();
  return schema;
}

const Schema& IdmSchema() {
  using I = IdmConfig;
  static const Schema schema = MakeSchema<I>(
      "IdmConfig",
      {Number("time_headway_s", &I::time_headway_s, Positive(), "T, desired time headway, s"),
       Number("min_gap_m", &I::min_gap_m, Positive(), "s0, bumper gap at standstill, m"),
       Number("max_accel_mps2", &I::max_accel_mps2, Positive(), "a, maximum acceleration, m/s^2"),
       Number("comfort_decel_mps2", &I::comfort_decel_mps2, Positive(),
              "b, comfortable deceleration, m/s^2"),
       Number("exponent", &I::exponent, Positive(), "delta, acceleration exponent, 1")});
  return schema;
}

void ReadModels(const ReadContext& context, const Field& field, void* owner) {
  auto& models = static_cast<TrafficConfig*>(owner)->models;
  const std::vector<detail::ListItem> items = detail::ReadStringList(context, field);
  if (items.empty()) Fail(context, field, "models must list at least one vehicle model");
  const std::vector<std::string> known = VehicleModelNames();
  models.clear();
  for (const auto& item : items) {
    if (!FindVehicleModel(item.value)) {
      Fail(context, field.path, item.mark,
           "unknown vehicle model '" + item.value + "' (known: " + detail::JoinNames(known) + ")");
    }
    models.push_back(item.value);
  }
}

void WriteModels(YAML::Emitter& out, const void* owner) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const auto& model : static_cast<const TrafficConfig*>(owner)->models) out << model;
  out << YAML::EndSeq;
}

void CheckSpeedFactorOrder(const ReadContext& context, const Field&, const Fields& fields,
                           const void* owner) {
  const auto& traffic = *static_cast<const TrafficConfig*>(owner);
  const Field* min = fields.Find("speed_factor_min");
  const Field* max = fields.Find("speed_factor_max");
  if ((!min && !max) || traffic.speed_factor_min <= traffic.speed_factor_max) return;
  Fail(context, max ? *max : *min,
       "speed_factor_min (" + detail::FormatNumber(traffic.speed_factor_min) +
           ") must be <= speed_factor_max (" + detail::FormatNumber(traffic.speed_factor_max) +
           ")");
}

const Schema& TrafficSchema() {
  using T = TrafficConfig;
  static const Schema schema = [] {
    FieldSpec models = Custom(
        "models", &T::models, "list of vehicle models",
        "NPC models, drawn uniformly per NPC (a model listed twice is drawn twice as often)");
    models.read = ReadModels;
    models.write = WriteModels;
    Range vehicles = In(0, 1000);
    vehicles.split = true;
    return WithCheck(
        MakeSchema<T>(
            "TrafficConfig",
            {Integer("vehicles", &T::vehicles, vehicles, "NPCs, not counting the ego"),
             std::move(models).Example("[van, truck]"),
             Number("speed_factor_min", &T::speed_factor_min, InOpenClosed(0, 2),
                    "desired speed = factor x posted limit, factor uniform from this, 1")
                 .Example("0.9"),
             Number("speed_factor_max", &T::speed_factor_max, InOpenClosed(0, 2),
                    "... to this, 1; at least speed_factor_min"),
             Number("spawn_gap_m", &T::spawn_gap_m,
                    AtLeast(8).Text("must be >= 8 (vehicles would overlap: trucks are 7.4 m long)"),
                    "least centre distance of spawned vehicles on a lane, m"),
             Section("idm", &T::idm, IdmSchema(), "NPC car following")}),
        CheckSpeedFactorOrder);
  }();
  return schema;
}

const Schema& EgoSchema() {
  using E = EgoConfig;
  static const Schema schema = WithCheck(
      MakeSchema<E>(
          "EgoConfig",
          {String("model", &E::model, "vehicle model").Known(VehicleModelNames, "vehicle model"),
           Choice("driver", &E::driver, kEgoDriverNames,
                  "planner: the paper's local planner and PID; idm: the NPCs' car following",
                  "driver"),
           Integer("spawn_lane", &E::spawn_lane,
                   AtLeast(-1).Text("must be a lane id >= 0, or -1 (chosen)"),
                   "road lane id of the start; -1: chosen from the seed"),
           Number("spawn_s_m", &E::spawn_s_m,
                  NonNegative().OrSentinel(-1).Text("must be >= 0, or -1 (chosen)"),
                  "arc length of the start on that lane, m; -1: its middle"),
           Number("initial_speed_mps", &E::initial_speed_mps, SpeedRange(),
                  "speed at t = 0, m/s; at most the model's top speed"),
           Number("speed_factor", &E::speed_factor, InOpenClosed(0, 2),
                  "idm driver: desired speed = factor x posted limit, 1"),
           Integer("goal_lane", &E::goal_lane,
                   AtLeast(-1).Text("must be a lane id >= 0, or -1 (random goals)"),
                   "planner driver: the route's goal lane; -1: random goals chained"),
           Number("goal_s_m", &E::goal_s_m,
                  NonNegative().OrSentinel(-1).Text("must be >= 0, or -1 (the lane's middle)"),
                  "the goal on goal_lane, m; -1: its middle")}),
      CheckEgoSpeed);
  return schema;
}

const Schema& OutputSchema() {
  using O = OutputConfig;
  static const Schema schema =
      MakeSchema<O>("OutputConfig", {String("dir", &O::dir, "output directory; empty: out/<name>"),
                                     Bool("trace", &O::trace, "write trace.csv")});
  return schema;
}

/// duration_s / dt_s ticks: at most ScenarioLimits::kMaxTicks (each keeps a record in memory).
void CheckTicks(const ReadContext& context, const Fields& fields, const Scenario& scenario) {
  const double ticks = scenario.duration_s / scenario.dt_s;
  if (ticks <= ScenarioLimits::kMaxTicks) return;
  const Field* duration = fields.Find("duration_s");
  const Field* at = duration ? duration : fields.Find("dt_s");
  const std::string message = "duration_s " + detail::FormatNumber(scenario.duration_s) +
                              " s at dt_s " + detail::FormatNumber(scenario.dt_s) + " s is " +
                              detail::FormatNumber(ticks) +
                              " ticks, above the limit of 2000000 ticks (27.8 h at dt_s 0.05)";
  if (at) Fail(context, *at, message);
  Fail(context, "duration_s", YAML::Mark::null_mark(), message);
}

void CheckName(const ReadContext& context, const Field&, const Fields& fields, const void* owner) {
  const Field* field = fields.Find("name");
  if (!field) {
    Fail(context, "name", YAML::Mark::null_mark(),
         "is required (it names the run and its output directory)");
  }
  const std::string& name = static_cast<const Scenario*>(owner)->name;
  if (name.empty()) Fail(context, *field, "name must not be empty");
  // The name becomes out/<name>: nothing in it may climb out of out/ ("..\0" is ".." to the
  // kernel, so control characters are refused too).
  const bool control = std::any_of(name.begin(), name.end(),
                                   [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  detail::Require(context, *field,
                  name.find('/') == std::string::npos && name != "." && name != ".." && !control,
                  "must be a plain directory name (no '/' or control characters, not '.' or '..')");
}

void CheckScenario(const ReadContext& context, const Field& section, const Fields& fields,
                   const void* owner) {
  CheckName(context, section, fields, owner);
  CheckTicks(context, fields, *static_cast<const Scenario*>(owner));
}

FieldSpec ListField(FieldSpec field, void (*read)(const ReadContext&, const Field&, void*),
                    void (*write)(YAML::Emitter&, const void*)) {
  field.read = read;
  field.write = write;
  return field;
}

}  // namespace

const Schema& ActorSchema() {
  using A = ActorConfig;
  static const Schema schema = WithCheck(
      MakeSchema<A>(
          "ActorConfig",
          {String("name", &A::name, "required, unique: events name the actor by it"),
           String("model", &A::model, "vehicle model").Known(VehicleModelNames, "vehicle model"),
           Number("ahead_of_ego_m", &A::ahead_of_ego_m,
                  NonNegative().OrSentinel(-1).Text("must be >= 0, or -1 (placed by lane)"),
                  "placed this far along the ego's route, m (centre to centre); -1: by lane"),
           Choice("side", &A::side, kLaneSideNames,
                  "ahead_of_ego_m: on the lane beside the route's"),
           Integer("lane", &A::lane,
                   AtLeast(-1).Text("must be a lane id >= 0, or -1 (placed ahead of the ego)"),
                   "or placed on this lane id, at s_m"),
           Number("s_m", &A::s_m, NonNegative(), "lane: arc length, m"),
           Number("speed_mps", &A::speed_mps, SpeedRange(),
                  "initial and held speed until an event changes it, m/s; at most the model's top "
                  "speed"),
           Bool("ignore_junctions", &A::ignore_junctions,
                "drives through junctions without yielding"),
           Internal("line", &A::line, "the line it was written on")}),
      CheckActorSpeed);
  return schema;
}

const Schema& EventSchema() {
  using E = EventConfig;
  static const Schema schema = MakeSchema<E>(
      "EventConfig",
      {Number("at_s", &E::at_s, NonNegative(), "required: when, s"),
       String("actor", &E::actor, "required: the actor's name"),
       Choice("action", &E::action, kEventActionNames, "required: what the actor does"),
       Number("speed_mps", &E::speed_mps, SpeedRange(), "set_speed (required): new target, m/s"),
       Number("accel_mps2", &E::accel_mps2, InOpenClosed(0, 10),
              "set_speed: toward a higher speed, m/s^2"),
       Number("decel_mps2", &E::decel_mps2, InOpenClosed(0, 10),
              "set_speed, brake: toward a lower speed, m/s^2"),
       Choice("side", &E::side, kLaneChangeSideNames, "change_lane: to this side"),
       Number("duration_s", &E::duration_s, Positive(), "change_lane: how long it takes, s"),
       Internal("line", &E::line, "the line it was written on")});
  return schema;
}

const Schema& ScenarioSchema() {
  using S = Scenario;
  static const Schema schema = [] {
    Range dt = InOpenClosed(0, 1);
    dt.split = true;
    FieldSpec lidar = Section("lidar", &S::lidar, LidarSchema(),
                              "the lidar; a block turns it on (with ground truth too)");
    lidar.after_read = [](void* owner) { static_cast<Scenario*>(owner)->lidar_block = true; };
    lidar.is_printed = [](const void* owner) {
      return static_cast<const Scenario*>(owner)->UsesLidar();
    };
    return WithCheck(
        MakeSchema<S>(
            "Scenario",
            {Internal("source_path", &S::source_path, "the file's path"),
             String("name", &S::name, "required: names the run and its output directory"),
             Unsigned("seed", &S::seed, "seeds every random draw"),
             Number("duration_s", &S::duration_s, NonNegative(), "simulated time, s"),
             Number("dt_s", &S::dt_s, dt, "the fixed step, s"),
             Section("town", &S::town, TownSchema(), "the town (`town: NAME` is its preset)"),
             Section("traffic", &S::traffic, TrafficSchema(), "NPC traffic"),
             Section("ego", &S::ego, EgoSchema(), "the ego vehicle"),
             ListField(Custom("actors", &S::actors, "list of actors", "scripted vehicles"),
                       detail::ReadActorList, detail::WriteActorList)
                 .Example("[{name: a, lane: 3, s_m: 10}]"),
             ListField(
                 Custom("events", &S::events, "list of events", "changes of the actors' behaviour"),
                 detail::ReadEventList, detail::WriteEventList)
                 .Example("[{at_s: 1, actor: a, action: brake}]"),
             Section("perception", &S::perception, PerceptionSchema(),
                     "the planner's obstacles and the lidar perception pipeline"),
             std::move(lidar),
             Internal("lidar_block", &S::lidar_block, "a `lidar:` key was written"),
             Section("planner", &S::planner, PlannerSchema(), "the local planner"),
             Section("control", &S::control, ControlSchema(), "the PID controller"),
             Section("render", &S::render, RenderSchema(),
                     "off-screen frames; a block turns them on"),
             Section("output", &S::output, OutputSchema(), "what is written where"),
             ListField(Custom("expect", &S::expect, "map of metric: {min, max}",
                              "bounds on metrics.json keys (dotted paths); exit 1 if broken"),
                       detail::ReadExpectMap, detail::WriteExpectMap)
                 .Example("{collisions.total: {max: 0}}"),
             Internal("marks", &S::marks, "where each key was written"),
             Internal("override_origins", &S::override_origins, "the --set of each key")}),
        CheckScenario);
  }();
  return schema;
}

}  // namespace jointsim::sim::schema

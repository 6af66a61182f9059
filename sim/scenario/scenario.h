#pragma once
// A scenario as plain config structs with in-class defaults. YAML is read only by
// LoadScenario (scenario_loader.cpp); everything else receives these structs.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/vehicle_controller.h"
#include "perception/pipeline.h"
#include "planning/planner_config.h"
#include "sim/common/enum_names.h"
#include "sim/lidar/lidar_config.h"
#include "sim/render/render_config.h"
#include "sim/town/town.h"
#include "sim/traffic/traffic_config.h"

namespace jointsim::sim {

/// What a scenario may ask for (README "Limits"). Beyond these a run is an authoring mistake: it
/// would not fit in memory, would take hours per simulated second, or would not be physical.
struct ScenarioLimits {
  /// Any speed in a scenario (ego, actors, events): 252 km/h, above every vehicle model's top
  /// speed (each model's own max_speed_mps is checked as well).
  static constexpr double kMaxSpeedMps = 70.0;
  /// duration_s / dt_s. A run keeps its per-tick records (trace, timings, metrics, detection
  /// rows) in unnamed temporary files until the end (core/spool.h): measured 1.6 kB a tick on a
  /// town01 lidar run, so 2,000,000 ticks (27.8 h at dt_s 0.05) need about 3.3 GB of temporary
  /// disk, and the per-tick series read back at the end a few hundred MB of memory.
  static constexpr double kMaxTicks = 2'000'000;
  /// Lidar channels x columns cast every tick unless lidar.allow_expensive: 15x the HDL-64E's
  /// 64 x 1042 = 66,688.
  static constexpr double kMaxLidarRaysPerTick = 1'000'000;
  /// The lidar's measured cost per ray on the reference machine (2 cores, one thread, the
  /// town01 CI scene: 6.6 ms for 66,688 rays at a load of 8), for the expected-cost warning: ns.
  static constexpr double kLidarNsPerRay = 100.0;
};

// The scenario's choices, parsed to these enums at load; each table gives the YAML names.

enum class EgoDriver : uint8_t {
  kPlanner,  ///< the paper's local planner + PID
  kIdm,      ///< the NPCs' Intelligent Driver Model on the ego's lanes
};
inline constexpr std::array<EnumName<EgoDriver>, 2> kEgoDriverNames = {
    {{EgoDriver::kPlanner, "planner"}, {EgoDriver::kIdm, "idm"}}};

enum class PerceptionSource : uint8_t {
  kGroundTruth,  ///< every vehicle within sensing_range_m
  kLidar,        ///< the confirmed tracks of the perception pipeline on the lidar cloud
};
inline constexpr std::array<EnumName<PerceptionSource>, 2> kPerceptionSourceNames = {
    {{PerceptionSource::kGroundTruth, "ground_truth"}, {PerceptionSource::kLidar, "lidar"}}};

enum class EventAction : uint8_t {
  kSetSpeed,    ///< a new target speed
  kBrake,       ///< to a stop
  kChangeLane,  ///< to the lane beside
};
inline constexpr std::array<EnumName<EventAction>, 3> kEventActionNames = {
    {{EventAction::kSetSpeed, "set_speed"},
     {EventAction::kBrake, "brake"},
     {EventAction::kChangeLane, "change_lane"}}};

/// A lane beside another, seen in its direction of travel.
enum class LaneSide : uint8_t { kNone, kLeft, kRight };
inline constexpr std::array<EnumName<LaneSide>, 3> kLaneSideNames = {
    {{LaneSide::kNone, "none"}, {LaneSide::kLeft, "left"}, {LaneSide::kRight, "right"}}};
/// A lane change goes somewhere: the sides without "none".
inline constexpr std::array<EnumName<LaneSide>, 2> kLaneChangeSideNames = {
    {{LaneSide::kLeft, "left"}, {LaneSide::kRight, "right"}}};

constexpr std::string_view NameOf(EgoDriver value) { return EnumNameOf(kEgoDriverNames, value); }
constexpr std::string_view NameOf(PerceptionSource value) {
  return EnumNameOf(kPerceptionSourceNames, value);
}
constexpr std::string_view NameOf(EventAction value) {
  return EnumNameOf(kEventActionNames, value);
}
constexpr std::string_view NameOf(LaneSide value) { return EnumNameOf(kLaneSideNames, value); }

struct EgoConfig {
  std::string model = "sedan";
  EgoDriver driver = EgoDriver::kPlanner;
  int spawn_lane = -1;      ///< road lane id; -1: chosen from the seed
  double spawn_s_m = -1.0;  ///< arc length on that lane; -1: chosen (middle of the lane)
  double initial_speed_mps = 0.0;
  double speed_factor = 1.0;  ///< idm driver: desired speed = factor × posted limit
  /// planner driver: the route's goal. -1: random goals chained for as long as the run lasts.
  int goal_lane = -1;
  double goal_s_m = -1.0;  ///< on goal_lane; -1: its middle
};

/// Where the planner's obstacles come from, and the lidar perception pipeline's parameters.
struct PerceptionConfig {
  /// ground_truth: every vehicle within sensing_range_m; lidar: the confirmed tracks of the
  /// perception pipeline on the lidar cloud (the lidar's parameters are Scenario::lidar).
  PerceptionSource source = PerceptionSource::kGroundTruth;
  double sensing_range_m = 60.0;  ///< ground truth: vehicles whose centre is this close
  /// lidar: the planner receives the perception output of this many ticks earlier (0: the
  /// current tick's), a deterministic model of the paper's asynchronous nodes.
  int latency_ticks = 0;
  perception::PipelineConfig pipeline;  ///< lidar: the perception stages (perception/pipeline.h)
};

/// A scripted vehicle (DESIGN.md "actors"): a lead car, a stopped car, a cut-in or crossing car.
struct ActorConfig {
  std::string name;
  std::string model = "sedan";
  /// Placed ahead_of_ego_m along the ego's route (centre to centre), on the lane beside the
  /// route's when side is "left"/"right"; or, with lane >= 0, at s_m on that lane.
  double ahead_of_ego_m = -1.0;
  LaneSide side = LaneSide::kNone;
  int lane = -1;
  double s_m = 0.0;
  double speed_mps = 0.0;         ///< initial and held speed until an event changes it
  bool ignore_junctions = false;  ///< drives through junctions without yielding
  int line = 0;
};

/// A change of an actor's behaviour at a time (DESIGN.md "events").
struct EventConfig {
  double at_s = 0.0;
  std::string actor;
  EventAction action = EventAction::kSetSpeed;
  double speed_mps = 0.0;           ///< set_speed: the new target
  double accel_mps2 = 1.5;          ///< set_speed: toward a higher speed
  double decel_mps2 = 3.0;          ///< set_speed / brake: toward a lower speed (brake: to a stop)
  LaneSide side = LaneSide::kLeft;  ///< change_lane: left or right
  double duration_s = 3.0;          ///< change_lane
  int line = 0;
};

struct OutputConfig {
  std::string dir;    ///< empty: out/<name>
  bool trace = true;  ///< write trace.csv
};

/// One `expect:` entry: a metrics.json key (dotted path) and its bounds.
struct ExpectBound {
  std::string metric;
  std::optional<double> min;
  std::optional<double> max;
  int line = 0;  ///< where it was written, for the report
};

/// Where a key was written: file line and column (1-based), for later validation messages.
struct SourceMark {
  int line = 0;
  int column = 0;
};

struct Scenario {
  std::string source_path;
  std::string name;
  uint64_t seed = 1;
  double duration_s = 60.0;
  double dt_s = 0.05;
  TownConfig town;
  TrafficConfig traffic;
  EgoConfig ego;
  std::vector<ActorConfig> actors;
  std::vector<EventConfig> events;
  PerceptionConfig perception;
  /// The lidar. It runs when perception.source is lidar or when a `lidar:` block is written
  /// (with ground truth driving the planner, the cloud is still there for evaluation and
  /// --save-clouds); otherwise no lidar scene is built at all.
  LidarConfig lidar;
  bool lidar_block = false;  ///< the file (or an override) has a `lidar:` key
  bool UsesLidar() const { return lidar_block || perception.source == PerceptionSource::kLidar; }
  /// The local planner's parameters (the ego's size and dt are taken from the ego model and
  /// the scenario's dt_s, not from here).
  planning::PlannerConfig planner;
  control::ControllerConfig control;  ///< dt likewise from dt_s
  /// Off-screen frames: on with a `render:` block (or `jointsim run --render`).
  RenderConfig render;
  OutputConfig output;
  std::vector<ExpectBound> expect;
  /// Marks of every key that was read, by dotted path ("traffic.vehicles").
  std::map<std::string, SourceMark> marks;
  /// Keys set on the command line, by dotted path, with the "--set key=value" that set them:
  /// errors about them name the override instead of a file line.
  std::map<std::string, std::string> override_origins;

  SourceMark MarkOf(const std::string& key_path) const;
};

/// An error in a scenario file or override; what() is "FILE:LINE:COL: key 'K': message".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats an error about key_path in the style every scenario error uses.
ScenarioError MakeScenarioError(const Scenario& scenario, const std::string& key_path,
                                const std::string& message);

/// Reads a scenario file. overrides are "key.path=value" strings (from --set), applied on the
/// YAML tree before conversion; a value is parsed as YAML (so "[a, b]" is a list).
/// Throws ScenarioError for unreadable files, bad YAML, unknown keys, wrong types and
/// out-of-range values; never returns a half-filled scenario.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// LoadScenario on text already read; path only names the source in errors (the fuzzer's entry).
Scenario LoadScenarioText(const std::string& text, const std::string& path,
                          const std::vector<std::string>& overrides = {});

/// The resolved scenario (defaults, file and overrides) as YAML that LoadScenario reads back to
/// the same scenario: `jointsim validate FILE --print-config`.
std::string ScenarioToYaml(const Scenario& scenario);

/// Rays the lidar casts every tick: its rings (64 for the HDL-64E) x columns.
double LidarRaysPerTick(const LidarConfig& lidar);
/// "512 x 36000 = 18432000 lidar rays per tick (about 1.8 s of ray casting per tick at 100 ns
/// per ray)", for the error and the warning about an expensive lidar.
std::string LidarCostText(const LidarConfig& lidar);

/// Authoring mistakes that do not stop a run, one "FILE:LINE:COL: key 'a.b': warning: ..." each:
/// an event after the run's end, a lidar above ScenarioLimits::kMaxLidarRaysPerTick that
/// lidar.allow_expensive lets through (with its expected cost).
std::vector<std::string> ScenarioWarnings(const Scenario& scenario);

/// docs/scenario_reference.md: every key with its type, default, valid values and unit.
std::string ScenarioReference();

}  // namespace jointsim::sim

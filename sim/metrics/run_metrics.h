#pragma once
// The run's deterministic figures (METRICS.md "Planning and safety" and the traffic figures),
// accumulated after every tick and written as metrics.json. Wall-clock times never enter here.

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/hash.h"
#include "core/spool.h"
#include "sim/metrics/ego_evaluation.h"
#include "sim/tick_record.h"
#include "sim/world.h"

namespace jointsim::sim {

/// What metrics.json says about a run besides what the records give: the scenario and the
/// route's figures at the end.
struct RunFacts {
  const Scenario* scenario = nullptr;
  bool planner = false;  ///< the ego is planner-driven (else idm)
  bool random_goals = true;
  double route_driven_m = 0.0;
  double route_length_m = 0.0;
  int goals_reached = 0;
  int events_failed = 0;  ///< events that could not be carried out
};
RunFacts RunFactsOf(const World& world);

class RunMetrics {
 public:
  explicit RunMetrics(const World& world);
  /// actors: index == actor id (0 the ego); ego_start: the ego's state before the first tick.
  RunMetrics(std::vector<Actor> actors, const VehicleState& ego_start);

  /// Reads the record of a Step and its ego evaluation.
  void Record(const TickRecord& record, const EgoEvaluation& ego);

  uint64_t state_hash() const { return hash_.value(); }
  nlohmann::ordered_json ToJson(const RunFacts& facts) const;
  nlohmann::ordered_json ToJson(const World& world) const { return ToJson(RunFactsOf(world)); }

 private:
  struct VehicleClock {
    double stopped_s = 0.0;      ///< current stop, not counting time held by a red light
    double stopped_any_s = 0.0;  ///< current stop, all of it
  };

  std::vector<Actor> actors_;
  size_t town_warnings_ = 0;  ///< an OpenDRIVE map's recoverable oddities
  void RecordStops(const TickRecord& record);
  void RecordEgo(const TickRecord& record, const EgoEvaluation& status);
  void RecordClearance(const std::vector<VehicleState>& vehicles);
  nlohmann::ordered_json CollisionsJson() const;
  nlohmann::ordered_json TrafficJson() const;
  nlohmann::ordered_json EgoJson(const RunFacts& facts) const;
  nlohmann::ordered_json SafetyJson(const RunFacts& facts) const;

  core::Fnv1a64 hash_;
  std::vector<ContactEvent> contacts_;
  std::vector<VehicleClock> clocks_;
  double max_stopped_s_ = 0.0;
  double max_stopped_any_s_ = 0.0;
  int max_stopped_actor_ = -1;
  std::vector<int> stopped_over_90s_;  ///< actors that once stood > 90 s outside a red light
  double npc_speed_sum_ = 0.0;
  int64_t npc_speed_samples_ = 0;
  int64_t ticks_ = 0;

  // The ego.
  double ego_distance_m_ = 0.0;
  double ego_time_stopped_s_ = 0.0;
  int64_t ego_ticks_by_case_[kEgoCaseCount] = {};
  int red_light_violations_ = 0;
  double ego_time_held_by_red_s_ = 0.0;
  double min_blocking_gap_m_ = INFINITY;
  int64_t phantom_blocking_ticks_ = 0;  ///< lidar: blocked by a perceived obstacle only
  int64_t missed_blocking_ticks_ = 0;   ///< lidar: truly blocked, perceived free
  double min_clearance_m_ = INFINITY;
  int min_clearance_actor_ = -1;
  Eigen::Vector2d ego_last_position_ = Eigen::Vector2d::Zero();
  double ego_last_speed_ = 0.0;
  double ego_last_accel_ = 0.0;
  // Per-tick series, kept on disk (core/spool.h) so a long run's memory stays flat.
  core::SpooledVector<double> following_m_;
  core::SpooledVector<double> headway_s_;
  core::SpooledVector<double> ttc_s_;
  core::SpooledVector<double> abs_accel_;
  core::SpooledVector<double> abs_jerk_;
};

/// Looks up a dotted key ("collisions.npc_npc") in metrics JSON; nullptr if absent.
const nlohmann::ordered_json* FindMetric(const nlohmann::ordered_json& metrics,
                                         const std::string& dotted_key);

}  // namespace jointsim::sim

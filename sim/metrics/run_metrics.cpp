#include "sim/metrics/run_metrics.h"

#include <algorithm>
#include <cstdio>

#include "sim/metrics/distribution.h"

namespace jointsim::sim {
namespace {

constexpr double kStoppedSpeedMps = 0.1;
constexpr double kDeadlockLimitS = 90.0;    // the foundation issue's "no deadlock" bound
constexpr int kHistogramBins = 60;          // 1 m bins, the last one open
constexpr double kClearanceCutoffM = 10.0;  // no vehicle is longer than 2 x 5 m

nlohmann::ordered_json FiniteOrNull(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

std::string HexHash(uint64_t h) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

RunFacts RunFactsOf(const World& world) {
  RunFacts facts;
  facts.scenario = &world.scenario();
  if (const PlannerEgo* planner = world.planner_ego()) {
    facts.planner = true;
    facts.random_goals = planner->random_goals();
    facts.route_driven_m = planner->route_driven_m();
    facts.route_length_m = planner->route_length_m();
    facts.goals_reached = planner->goals_reached();
  }
  facts.events_failed = world.events_failed();
  return facts;
}

RunMetrics::RunMetrics(const World& world) : RunMetrics(world.actors(), world.vehicles().front()) {
  town_warnings_ = world.town().warnings.size();
}

RunMetrics::RunMetrics(std::vector<Actor> actors, const VehicleState& ego_start)
    : actors_(std::move(actors)), clocks_(actors_.size()) {
  ego_last_position_ = ego_start.T_world_vehicle.translation();
  ego_last_speed_ = ego_start.speed_mps;
}

void RunMetrics::Record(const TickRecord& record, const EgoEvaluation& status) {
  ++ticks_;
  for (const VehicleState& v : record.vehicles) {
    hash_.Add(v.T_world_vehicle.x_m);
    hash_.Add(v.T_world_vehicle.y_m);
    hash_.Add(v.T_world_vehicle.yaw_rad);
    hash_.Add(v.speed_mps);
  }
  for (const ContactEvent& c : record.contacts) contacts_.push_back(c);
  RecordStops(record);
  RecordEgo(record, status);
}

void RunMetrics::RecordStops(const TickRecord& record) {
  const double dt = record.dt_s;
  const auto& vehicles = record.vehicles;
  for (size_t i = 0; i < vehicles.size(); ++i) {
    VehicleClock& clock = clocks_[i];
    if (vehicles[i].speed_mps >= kStoppedSpeedMps) {
      clock = {};
      continue;
    }
    clock.stopped_any_s += dt;
    if (!record.held_by_red[i]) clock.stopped_s += dt;
    max_stopped_any_s_ = std::max(max_stopped_any_s_, clock.stopped_any_s);
    if (clock.stopped_s > max_stopped_s_) {
      max_stopped_s_ = clock.stopped_s;
      max_stopped_actor_ = static_cast<int>(i);
    }
    const int id = static_cast<int>(i);
    if (clock.stopped_s > kDeadlockLimitS &&
        std::find(stopped_over_90s_.begin(), stopped_over_90s_.end(), id) ==
            stopped_over_90s_.end()) {
      stopped_over_90s_.push_back(id);
    }
  }
  for (size_t i = 0; i < vehicles.size(); ++i) {
    if (actors_[i].role != ActorRole::kNpc) continue;
    npc_speed_sum_ += vehicles[i].speed_mps;
    ++npc_speed_samples_;
  }
}

void RunMetrics::RecordEgo(const TickRecord& record, const EgoEvaluation& status) {
  const double dt = record.dt_s;
  const VehicleState& ego = record.vehicles.front();
  ego_distance_m_ += (ego.T_world_vehicle.translation() - ego_last_position_).norm();
  ego_last_position_ = ego.T_world_vehicle.translation();
  if (ego.speed_mps < kStoppedSpeedMps) ego_time_stopped_s_ += dt;
  ++ego_ticks_by_case_[static_cast<int>(record.ego.speed_case)];
  red_light_violations_ += status.entered_on_red ? 1 : 0;
  if (status.held_by_red) ego_time_held_by_red_s_ += dt;
  if (status.blocking_actor >= 0)
    min_blocking_gap_m_ = std::min(min_blocking_gap_m_, status.blocking_gap_m);
  phantom_blocking_ticks_ += status.phantom_blocking ? 1 : 0;
  missed_blocking_ticks_ += status.missed_blocking ? 1 : 0;
  RecordClearance(record.vehicles);
  if (status.lead_actor >= 0) {
    following_m_.push_back(status.gap_m);
    if (!std::isnan(status.time_headway_s)) headway_s_.push_back(status.time_headway_s);
    if (!std::isnan(status.ttc_s)) ttc_s_.push_back(status.ttc_s);
  }
  const double accel = (ego.speed_mps - ego_last_speed_) / dt;
  abs_accel_.push_back(std::abs(accel));
  if (ticks_ > 1) abs_jerk_.push_back(std::abs(accel - ego_last_accel_) / dt);
  ego_last_speed_ = ego.speed_mps;
  ego_last_accel_ = accel;
}

// Clearance: the least distance between the ego's footprint and any other vehicle's.
void RunMetrics::RecordClearance(const std::vector<VehicleState>& vehicles) {
  const VehicleState& ego = vehicles.front();
  const core::OrientedBox ego_box{ego.T_world_vehicle.translation(), ego.T_world_vehicle.yaw_rad,
                                  actors_[0].model->length_m, actors_[0].model->width_m};
  for (size_t i = 1; i < vehicles.size(); ++i) {
    const double centre_distance =
        (vehicles[i].T_world_vehicle.translation() - ego_box.centre).norm();
    if (centre_distance - kClearanceCutoffM > min_clearance_m_) continue;
    const VehicleModel& m = *actors_[i].model;
    const core::OrientedBox box{vehicles[i].T_world_vehicle.translation(),
                                vehicles[i].T_world_vehicle.yaw_rad, m.length_m, m.width_m};
    const double clearance = core::BoxDistance(ego_box, box);
    if (clearance < min_clearance_m_) {
      min_clearance_m_ = clearance;
      min_clearance_actor_ = static_cast<int>(i);
    }
  }
}

nlohmann::ordered_json RunMetrics::CollisionsJson() const {
  using Json = nlohmann::ordered_json;
  Json collisions;
  int ego_vehicle = 0, ego_static = 0, npc_npc = 0, npc_static = 0;
  Json events = Json::array();
  for (const ContactEvent& c : contacts_) {
    const bool ego = c.actor_a == 0;
    const bool with_static = c.actor_b < 0;
    (ego ? (with_static ? ego_static : ego_vehicle) : (with_static ? npc_static : npc_npc))++;
    events.push_back({{"time_s", c.time_s},
                      {"actor_a", c.actor_a},
                      {"actor_b", c.actor_b},
                      {"static_class", with_static ? SemanticClassName(c.static_class) : ""},
                      {"relative_speed_mps", c.relative_speed_mps}});
  }
  collisions["ego_vehicle"] = ego_vehicle;
  collisions["ego_static"] = ego_static;
  collisions["ego_total"] = ego_vehicle + ego_static;
  collisions["npc_npc"] = npc_npc;
  collisions["npc_static"] = npc_static;
  collisions["events"] = events;
  return collisions;
}

nlohmann::ordered_json RunMetrics::TrafficJson() const {
  nlohmann::ordered_json traffic;
  traffic["npc_mean_speed_mps"] =
      FiniteOrNull(npc_speed_sum_ / static_cast<double>(npc_speed_samples_));  // 0/0: null
  traffic["max_stopped_outside_red_s"] = max_stopped_s_;
  traffic["max_stopped_outside_red_actor"] = max_stopped_actor_;
  traffic["max_stopped_any_s"] = max_stopped_any_s_;
  traffic["vehicles_stopped_over_90s"] = stopped_over_90s_.size();
  return traffic;
}

nlohmann::ordered_json RunMetrics::EgoJson(const RunFacts& facts) const {
  using Json = nlohmann::ordered_json;
  const Scenario& sc = *facts.scenario;
  Json ego;
  ego["model"] = sc.ego.model;
  ego["driver"] = std::string(NameOf(sc.ego.driver));
  ego["distance_m"] = ego_distance_m_;
  ego["mean_speed_mps"] =
      ticks_ > 0 ? ego_distance_m_ / (static_cast<double>(ticks_) * sc.dt_s) : 0.0;
  ego["time_stopped_s"] = ego_time_stopped_s_;
  Json by_case;
  for (int c = 0; c < kEgoCaseCount; ++c) {
    by_case[EgoCaseName(static_cast<EgoCase>(c))] = ego_ticks_by_case_[c];
  }
  ego["ticks_by_case"] = by_case;
  ego["red_light_violations"] = red_light_violations_;
  Json route;
  if (facts.planner) {
    route["kind"] = facts.random_goals ? "random goals" : "fixed goal";
    route["driven_m"] = facts.route_driven_m;
    route["goals_reached"] = facts.goals_reached;
    route["completion_pct"] = facts.random_goals
                                  ? Json(nullptr)
                                  : Json(100.0 * facts.route_driven_m / facts.route_length_m);
  } else {
    route["kind"] = "lane following (idm)";
    route["driven_m"] = ego_distance_m_;
    route["goals_reached"] = nullptr;
    route["completion_pct"] = nullptr;
  }
  ego["route"] = route;
  ego["time_held_by_red_s"] = ego_time_held_by_red_s_;
  return ego;
}

nlohmann::ordered_json RunMetrics::SafetyJson(const RunFacts& facts) const {
  nlohmann::ordered_json safety;
  safety["min_gap_m"] = FiniteOrNull(min_blocking_gap_m_);
  safety["min_clearance_m"] = FiniteOrNull(min_clearance_m_);
  safety["min_clearance_actor"] = min_clearance_actor_;
  safety["phantom_blocking_ticks"] = phantom_blocking_ticks_;
  safety["missed_blocking_ticks"] = missed_blocking_ticks_;
  safety["d_buffer_m"] = facts.scenario->planner.d_buffer_m;
  safety["events_failed"] = facts.events_failed;
  return safety;
}

nlohmann::ordered_json RunMetrics::ToJson(const RunFacts& facts) const {
  using Json = nlohmann::ordered_json;
  const Scenario& sc = *facts.scenario;
  Json j;
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["town"] = sc.town.opendrive.empty() ? sc.town.preset : sc.town.opendrive;
  if (!sc.town.opendrive.empty()) j["town_warnings"] = town_warnings_;
  j["dt_s"] = sc.dt_s;
  j["ticks"] = ticks_;
  j["simulated_s"] = static_cast<double>(ticks_) * sc.dt_s;
  j["npc_vehicles"] = sc.traffic.vehicles;
  j["state_hash"] = HexHash(hash_.value());
  j["collisions"] = CollisionsJson();
  j["traffic"] = TrafficJson();
  j["safety"] = SafetyJson(facts);
  j["ego"] = EgoJson(facts);
  const std::vector<double> following_m = following_m_.Load();
  Json following = Summary(following_m, "m");
  following["histogram_1m"] = Histogram(following_m, 1.0, kHistogramBins);
  j["following_distance"] = following;
  j["time_headway"] = Summary(headway_s_.Load(), "s");
  j["ttc"] = Summary(ttc_s_.Load(), "s");
  j["comfort"] = {{"accel", Summary(abs_accel_.Load(), "mps2")},
                  {"jerk", Summary(abs_jerk_.Load(), "mps3")}};
  return j;
}

const nlohmann::ordered_json* FindMetric(const nlohmann::ordered_json& metrics,
                                         const std::string& dotted_key) {
  const nlohmann::ordered_json* node = &metrics;
  size_t start = 0;
  while (start <= dotted_key.size()) {
    const size_t dot = dotted_key.find('.', start);
    const std::string part =
        dotted_key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

}  // namespace jointsim::sim

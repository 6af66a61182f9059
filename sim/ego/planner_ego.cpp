#include "sim/ego/planner_ego.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace jointsim::sim {
namespace {

constexpr double kRouteKeepAheadM = 300.0;   // random goals are chained to keep this much route
constexpr double kWaypointsBehindM = 4.0;    // waypoints handed to the planner behind the ego
constexpr double kWaypointsAheadM = 120.0;   // ... and ahead of it
constexpr double kLimitLookAheadM = 80.0;    // lower limits this far ahead slow the ego early
constexpr double kLimitDecelMps2 = 2.0;      // ... with this deceleration
constexpr double kEmergencyDecelMps2 = 2.0;  // needing more than this to stop: full brake
constexpr size_t kLanesAheadForTraffic = 6;
constexpr int kGoalTries = 32;

// Lanes from (from, s_from) to (to, s_to): the lane alone when the goal lies at least a metre
// ahead on it, otherwise the shortest path through the lane's successors (so a goal is never
// "reached" by standing still, even on a ring whose lane is its own successor).
std::optional<std::vector<int>> LanePath(const Town& town, int from, double s_from, int to,
                                         double s_to) {
  constexpr double kMinGoalAheadM = 1.0;
  if (from == to && s_to > s_from + kMinGoalAheadM) return std::vector<int>{from};
  std::optional<std::vector<int>> best;
  double best_length = INFINITY;
  for (int next : town.lane(from).successors) {
    auto path = FindLanePath(town, next, to);
    if (!path) continue;
    double length = 0.0;
    for (int lane : *path) length += town.lane(lane).centre.length();
    if (length < best_length) {
      best_length = length;
      path->insert(path->begin(), from);
      best = std::move(path);
    }
  }
  return best;
}

}  // namespace

PlannerEgo::PlannerEgo(const Scenario& scenario, const Town& town, const VehicleModel& model,
                       int lane, double s_m, const std::vector<double>& lane_speed_caps)
    : town_(town),
      model_(model),
      lane_speed_caps_(lane_speed_caps),
      planner_config_(scenario.planner),
      controller_([&] {
        control::ControllerConfig c = scenario.control;
        c.dt_s = scenario.dt_s;
        return c;
      }()),
      goal_rng_(scenario.seed, core::RandomPurpose::kRouteChoice, /*stream=*/1u << 20) {
  planner_config_.dt_s = scenario.dt_s;
  planner_config_.ego_length_m = model.length_m;
  planner_config_.ego_width_m = model.width_m;
  const Lane& start = town.lane(lane);
  state_.T_world_vehicle = {start.centre.PointAt(s_m).x(), start.centre.PointAt(s_m).y(),
                            start.centre.HeadingAt(s_m)};
  state_.speed_mps = scenario.ego.initial_speed_mps;

  const EgoConfig& ego = scenario.ego;
  random_goals_ = ego.goal_lane < 0;
  if (random_goals_) {
    route_ = MakeRoute(town, {lane}, s_m, s_m);
    while (route_.goal_s_m - s_m < kRouteKeepAheadM) ChainRandomGoal();
  } else {
    if (ego.goal_lane >= static_cast<int>(town.lanes.size()) ||
        town.lane(ego.goal_lane).kind != LaneKind::kRoad) {
      throw MakeScenarioError(
          scenario, "ego.goal_lane",
          "no road lane " + std::to_string(ego.goal_lane) + " in town '" + town.name + "'");
    }
    const double length = town.lane(ego.goal_lane).centre.length();
    const double goal_s = ego.goal_s_m >= 0.0 ? std::min(ego.goal_s_m, length) : 0.5 * length;
    const auto path = LanePath(town, lane, s_m, ego.goal_lane, goal_s);
    if (!path) {
      throw MakeScenarioError(scenario, "ego.goal_lane",
                              "lane " + std::to_string(ego.goal_lane) +
                                  " cannot be reached from the ego's start lane " +
                                  std::to_string(lane));
    }
    route_ = MakeRoute(town, *path, s_m, goal_s);
    goal_s_.push_back(route_.goal_s_m);
  }
  route_s_m_ = s_m;
  UpdateLanesAhead();
}

void PlannerEgo::ChainRandomGoal() {
  const int from = route_.lanes.back();
  const double from_s = route_.goal_s_m - route_.lane_start_m.back();
  std::vector<int> candidates;
  for (const Lane& l : town_.lanes) {
    if (l.kind == LaneKind::kRoad) candidates.push_back(l.id);  // its own lane too: a loop
  }
  for (int attempt = 0; attempt < kGoalTries; ++attempt) {
    const int goal =
        candidates[goal_rng_.Below(goals_drawn_++, static_cast<uint32_t>(candidates.size()))];
    const double goal_s = 0.5 * town_.lane(goal).centre.length();
    const auto path = LanePath(town_, from, from_s, goal, goal_s);
    if (!path) continue;
    route_.Extend(town_, *path, goal_s);
    goal_s_.push_back(route_.goal_s_m);
    return;
  }
  // Every town is strongly connected (tested), so this is a broken town, not a bad scenario.
  throw std::logic_error("PlannerEgo: no reachable goal from lane " + std::to_string(from));
}

void PlannerEgo::UpdateLanesAhead() {
  lanes_ahead_.clear();
  for (size_t k = lane_index_; k < route_.lanes.size() && k < lane_index_ + kLanesAheadForTraffic;
       ++k) {
    lanes_ahead_.push_back(route_.lanes[k]);
  }
}

double PlannerEgo::SpeedLimitAhead() const {
  double limit = lane_speed_caps_[static_cast<size_t>(route_.lanes[lane_index_])];
  const double front_s = route_s_m_ + 0.5 * model_.length_m;
  for (size_t k = lane_index_ + 1; k < route_.lanes.size(); ++k) {
    const double d = route_.lane_start_m[k] - front_s;
    if (d > kLimitLookAheadM) break;
    const double cap = lane_speed_caps_[static_cast<size_t>(route_.lanes[k])];
    limit = std::min(limit, std::sqrt(cap * cap + 2.0 * kLimitDecelMps2 * std::max(d, 0.0)));
  }
  return limit;
}

EgoPlan PlannerEgo::Plan(const core::Obstacles& obstacles_ego, double stop_line_m) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  route_.Waypoints(town_, route_s_m_ - kWaypointsBehindM, kWaypointsAheadM + kWaypointsBehindM,
                   planner_config_.waypoint_spacing_m, waypoints_);
  EgoPlan plan;
  plan.speed_limit_mps = SpeedLimitAhead();
  std::optional<double> stop;
  if (stop_line_m >= 0.0) stop = stop_line_m + 0.5 * model_.length_m;
  if (!random_goals_) {
    // The route's end is a stop too: the ego's origin stops stop_offset_m before it, so the
    // stop line is put that far beyond the goal point.
    const double to_end = route_.goal_s_m - route_s_m_ + planner_config_.stop_offset_m;
    stop = std::min(stop.value_or(INFINITY), to_end);
  }
  plan.stop_distance_m = stop;
  planning::PlannerInput input;
  input.route_world = waypoints_;
  input.T_world_ego = state_.T_world_vehicle;
  input.ego_speed_mps = state_.speed_mps;
  input.speed_limit_mps = plan.speed_limit_mps;
  input.obstacles_ego = obstacles_ego;
  input.stop_distance_m = stop;
  input.route_search_from = 0;
  plan.result.path = planning::GeneratePath(input, planner_config_);
  const auto path_end = Clock::now();
  plan.result.speed = planning::PlanSpeed(plan.result.path, input, planner_config_);
  plan.path_generation_ms = std::chrono::duration<double, std::milli>(path_end - start).count();
  plan.speed_planning_ms =
      std::chrono::duration<double, std::milli>(Clock::now() - path_end).count();
  return plan;
}

const core::Pose2& PlannerEgo::Drive(const EgoPlan& plan, double dt_s) {
  const planning::SpeedResult& speed = plan.result.speed;
  const planning::PathResult& path = plan.result.path;
  // The PID's brake is limited to 0.3 in normal driving (CARLA); when stopping short of what
  // blocks the path needs more than a gentle deceleration, brake fully (CARLA's emergency stop).
  double stop_gap = INFINITY;
  if (speed.speed_case != planning::SpeedCase::kFree) {
    const auto& blocking = path.collision.blocking;
    // Room left before the ego's front bumper is d_buffer from what blocks it.
    if (path.collision.blocked()) {
      stop_gap =
          blocking.distance_along_path_m - 0.5 * model_.length_m - planner_config_.d_buffer_m;
    }
    if (plan.stop_distance_m) {
      stop_gap = std::min(stop_gap, *plan.stop_distance_m - planner_config_.stop_offset_m);
    }
  }
  const double v = state_.speed_mps;
  const bool emergency = speed.target_speed_mps < v && v > 0.5 &&
                         v * v / (2.0 * std::max(stop_gap, 0.1)) > kEmergencyDecelMps2 &&
                         speed.speed_case != planning::SpeedCase::kFree;
  command_ = controller_.Step(path.target_pose_ego, speed.target_speed_mps, v, emergency);
  state_ = StepBicycle(state_, model_, command_, bicycle_config_, dt_s);
  return state_.T_world_vehicle;
}

std::pair<int, double> PlannerEgo::RoutePointAhead(double ahead_m) const {
  const double s = route_s_m_ + ahead_m;
  if (s > route_.goal_s_m) return {-1, 0.0};
  const size_t k = route_.LaneIndexAt(s);
  return {route_.lanes[k], s - route_.lane_start_m[k]};
}

void PlannerEgo::SyncPose(const core::Pose2& T_world_ego) {
  state_.T_world_vehicle = T_world_ego;
  // Progress along the route: the closest point within a short window ahead of the last one
  // (a window, not the whole route, because routes pass the same lanes again).
  const double window_min = route_s_m_ - 1.0;
  const double window_max = route_s_m_ + state_.speed_mps * 0.1 + 3.0;
  double best_s = route_s_m_;
  double best_distance = INFINITY;
  for (size_t k = lane_index_; k < route_.lanes.size() && route_.lane_start_m[k] <= window_max;
       ++k) {
    const core::Polyline& line = town_.lane(route_.lanes[k]).centre;
    const double start = route_.lane_start_m[k];
    const auto p =
        line.ProjectWithin(T_world_ego.translation(), window_min - start, window_max - start);
    if (p.distance_m < best_distance) {
      best_distance = p.distance_m;
      best_s = start + p.s_m;
    }
  }
  route_s_m_ = std::clamp(std::max(best_s, route_s_m_), route_.start_s_m, route_.goal_s_m);
  lane_index_ = route_.LaneIndexAt(route_s_m_);
  while (goals_reached_ < static_cast<int>(goal_s_.size()) &&
         route_s_m_ >= goal_s_[static_cast<size_t>(goals_reached_)] - 1.0) {
    ++goals_reached_;
  }
  if (random_goals_) {
    while (route_.goal_s_m - route_s_m_ < kRouteKeepAheadM) ChainRandomGoal();
  }
  UpdateLanesAhead();
}

}  // namespace jointsim::sim

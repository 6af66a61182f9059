#pragma once
// The ego driven by the paper's stack: a global route (A* on the lane graph, 2 m waypoints),
// the local planner (path generation, then speed planning) on the obstacles it is given, the
// CARLA-style PID controller and the bicycle vehicle model. It remembers the route, its
// progress along it, the controller's state and the vehicle's state across ticks.

#include <optional>
#include <vector>

#include "control/vehicle_controller.h"
#include "core/obstacle.h"
#include "core/random.h"
#include "planning/local_planner.h"
#include "sim/route/route.h"
#include "sim/scenario/scenario.h"
#include "sim/town/town.h"
#include "sim/vehicle/bicycle.h"

namespace jointsim::sim {

/// The local planner's result for one tick on the state at t, and what it took.
struct EgoPlan {
  planning::PlannerResult result;  ///< path (eqs. 9-15, Algorithms 1-2) and speed (eqs. 16-22)
  /// The stop the plan honoured, from the ego's origin (red light or the route's end); none when
  /// there is none. Drive brakes fully when stopping short of it needs it.
  std::optional<double> stop_distance_m;
  double speed_limit_mps = 0.0;     ///< v_max of this tick (lower limits ahead included)
  double path_generation_ms = 0.0;  ///< wall time (profile only)
  double speed_planning_ms = 0.0;
};

class PlannerEgo {
 public:
  /// Starts on `lane` at arc length s. Throws ScenarioError when the goal is unreachable.
  PlannerEgo(const Scenario& scenario, const Town& town, const VehicleModel& model, int lane,
             double s_m, const std::vector<double>& lane_speed_caps);

  /// The local planner on the state at t: path generation (eqs. 9-15, Algorithms 1-2), then
  /// speed planning (eqs. 16-22). stop_line_m: distance from the front bumper to a stop line it
  /// may not pass, or negative for none.
  EgoPlan Plan(const core::Obstacles& obstacles_ego, double stop_line_m);
  /// Controller and vehicle model over [t, t + dt) toward `plan`: the pose to command the body
  /// to.
  const core::Pose2& Drive(const EgoPlan& plan, double dt_s);
  /// After physics: the body's pose (contacts may have moved it), and the route progress.
  void SyncPose(const core::Pose2& T_world_ego);

  const BicycleState& state() const { return state_; }
  const control::ActuatorCommand& command() const { return command_; }
  /// The scenario's planner parameters with the ego's dimensions and the tick filled in.
  const planning::PlannerConfig& planner_config() const { return planner_config_; }
  /// For traffic: the lane the ego is on, then its next route lanes.
  const std::vector<int>& lanes_ahead() const { return lanes_ahead_; }
  int lane() const { return route_.lanes[lane_index_]; }
  double lane_s_m() const { return route_s_m_ - route_.lane_start_m[lane_index_]; }

  /// The lane and arc length on it of the route point `ahead_m` beyond the ego's position, or
  /// lane -1 when the route is shorter.
  std::pair<int, double> RoutePointAhead(double ahead_m) const;

  /// Route figures (METRICS.md "Route").
  double route_driven_m() const { return route_s_m_ - route_.start_s_m; }
  double route_length_m() const { return route_.length_m(); }
  int goals_reached() const { return goals_reached_; }
  bool random_goals() const { return random_goals_; }

 private:
  void ChainRandomGoal();
  void UpdateLanesAhead();
  double SpeedLimitAhead() const;

  const Town& town_;
  const VehicleModel& model_;
  const std::vector<double>& lane_speed_caps_;
  planning::PlannerConfig planner_config_;
  control::VehicleController controller_;
  BicycleConfig bicycle_config_;
  core::CounterRng goal_rng_;
  bool random_goals_ = true;
  uint64_t goals_drawn_ = 0;
  int goals_reached_ = 0;
  std::vector<double> goal_s_;  ///< route arc length of each chained goal

  Route route_;
  double route_s_m_ = 0.0;
  size_t lane_index_ = 0;
  std::vector<int> lanes_ahead_;
  std::vector<Eigen::Vector2d> waypoints_;
  BicycleState state_;
  control::ActuatorCommand command_;
};

}  // namespace jointsim::sim

#pragma once
// Speed planning (eqs. 16-22): a preferred speed per case, bounded by what the next step can
// reach, and capped so the ego can always stop short of what blocks it.

#include <cmath>
#include <optional>

#include "planning/planner_config.h"

namespace jointsim::planning {

/// Eq. 16's cases plus "stop" (a red light's stop line or the route's end).
enum class SpeedCase { kFree, kObstacle, kFollowing, kStop };
const char* ToString(SpeedCase speed_case);

/// Which branch of eq. 21 gave v_exc.
enum class SpeedBound { kNone, kZero, kReach };

struct SpeedQuery {
  double ego_speed_mps = 0.0;     ///< v_current
  double speed_limit_mps = 8.33;  ///< v_max, the road's limit
  /// d_pose of eq. 17: distance along the collision-free path from the ego to the pose the
  /// speed is planned toward (see PlanSpeed in local_planner.h for which pose).
  double d_pose_m = 0.0;
  bool blocked = false;                   ///< an obstacle lies on the path (Algorithm 1)
  double obstacle_distance_m = 0.0;       ///< d_obs / d_lead: along the path to its first crossing
  double obstacle_speed_mps = 0.0;        ///< v_lead
  bool obstacle_is_lead = false;          ///< same orientation: follow it (eq. 20), else eq. 18
  std::optional<double> stop_distance_m;  ///< along the path to a stop line, if any
};

struct SpeedResult {
  SpeedCase speed_case = SpeedCase::kFree;  ///< the case whose speed is lowest (binding)
  double d_brake_m = 0.0;                   ///< eq. 11 at the current speed
  double d_safe_m = 0.0;                    ///< eq. 19
  double d_pose_m = 0.0;                    ///< eq. 17
  double d_reach_m = 0.0;           ///< eq. 17: v dt + a_max dt^2 / 2, reachable in the next step
  double v_n_mps = 0.0;             ///< eq. 17, capped by the road limit (always a candidate)
  std::optional<double> v_obs_mps;  ///< eq. 18, when blocked by an obstacle
  std::optional<double> v_platoon_mps;  ///< eq. 20, when blocked by a lead vehicle
  std::optional<double> v_stop_mps;     ///< stop profile, when a stop distance is given
  double v_pre_mps = 0.0;               ///< eq. 16: the lowest candidate
  double v_reach_mps = 0.0;             ///< eq. 22
  double v_exc_mps = 0.0;               ///< eq. 21
  SpeedBound bound = SpeedBound::kNone;
  double v_safe_mps = INFINITY;   ///< safe-stopping cap (infinite when nothing blocks)
  bool safe_cap_active = false;   ///< the cap lowered v_exc
  double target_speed_mps = 0.0;  ///< min(v_exc, v_safe): the command to the controller
};

/// d_reach of eq. 17: v dt + a_max dt^2 / 2, the distance reachable in the next step.
double ReachDistance(double ego_speed_mps, const PlannerConfig& config);
/// Eq. 17: v_n = v + (d_pose - d_reach) dt, capped by the road limit.
double FreeSpeed(double ego_speed_mps, double d_pose_m, double speed_limit_mps,
                 const PlannerConfig& config);
/// Eq. 19: d_safe = d_brake + d_buffer.
double SafeDistance(double ego_speed_mps, const PlannerConfig& config);
/// Eq. 18: v_obs = v_appr + (d_obs - d_safe) / d_safe * v_appr.
double ObstacleSpeed(double ego_speed_mps, double d_obs_m, const PlannerConfig& config);
/// Eq. 20: v_platoon = v_lead + w (d_lead - d_safe) dt.
double PlatoonSpeed(double ego_speed_mps, double v_lead_mps, double d_lead_m,
                    const PlannerConfig& config);
/// The stop case: sqrt(2 b_stop (d_stop - stop_offset)), zero at and past the stop point.
double StopSpeed(double d_stop_m, const PlannerConfig& config);
/// Eq. 22: v_reach = v + a_max dt, clamped into [v_init, v_max] (v_max wins if v_max < v_init).
double ReachableSpeed(double ego_speed_mps, double speed_limit_mps, const PlannerConfig& config);
/// Eq. 21: 0 when v_pre < 0, v_reach when v_pre >= v_reach, else v_pre.
double BoundSpeed(double v_pre_mps, double v_reach_mps, SpeedBound* bound = nullptr);
/// The highest speed from which braking at comfort_decel_mps2 stops within gap_m:
/// sqrt(2 b max(gap, 0)).
double SafeStoppingSpeed(double gap_m, const PlannerConfig& config);

/// Eqs. 16-22 and the safe-stopping cap.
SpeedResult PlanSpeed(const SpeedQuery& query, const PlannerConfig& config);

}  // namespace jointsim::planning

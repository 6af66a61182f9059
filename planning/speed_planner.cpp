#include "planning/speed_planner.h"

#include <algorithm>
#include <cmath>

#include "planning/waypoints.h"

namespace jointsim::planning {

const char* ToString(SpeedCase speed_case) {
  switch (speed_case) {
    case SpeedCase::kFree:
      return "free";
    case SpeedCase::kObstacle:
      return "obstacle";
    case SpeedCase::kFollowing:
      return "following";
    case SpeedCase::kStop:
      return "stop";
  }
  return "unknown";
}

double ReachDistance(double ego_speed_mps, const PlannerConfig& config) {
  const double dt = config.dt_s;
  return ego_speed_mps * dt + 0.5 * config.a_max_mps2 * dt * dt;
}

double FreeSpeed(double ego_speed_mps, double d_pose_m, double speed_limit_mps,
                 const PlannerConfig& config) {
  const double d_reach_m = ReachDistance(ego_speed_mps, config);
  return std::min(ego_speed_mps + (d_pose_m - d_reach_m) * config.dt_s, speed_limit_mps);  // eq. 17
}

double SafeDistance(double ego_speed_mps, const PlannerConfig& config) {
  return BrakingDistance(ego_speed_mps, config) + config.d_buffer_m;  // eq. 19
}

double ObstacleSpeed(double ego_speed_mps, double d_obs_m, const PlannerConfig& config) {
  const double d_safe = SafeDistance(ego_speed_mps, config);
  return config.v_appr_mps + (d_obs_m - d_safe) / d_safe * config.v_appr_mps;  // eq. 18
}

double PlatoonSpeed(double ego_speed_mps, double v_lead_mps, double d_lead_m,
                    const PlannerConfig& config) {
  const double d_safe = SafeDistance(ego_speed_mps, config);
  return v_lead_mps + config.w_platoon * (d_lead_m - d_safe) * config.dt_s;  // eq. 20
}

double StopSpeed(double d_stop_m, const PlannerConfig& config) {
  return std::sqrt(2.0 * config.stop_decel_mps2 * std::max(d_stop_m - config.stop_offset_m, 0.0));
}

double ReachableSpeed(double ego_speed_mps, double speed_limit_mps, const PlannerConfig& config) {
  const double v_reach = ego_speed_mps + config.a_max_mps2 * config.dt_s;  // eq. 22
  return std::min(std::max(v_reach, config.v_init_mps), speed_limit_mps);
}

double BoundSpeed(double v_pre_mps, double v_reach_mps, SpeedBound* bound) {
  SpeedBound branch = SpeedBound::kNone;
  double v_exc = v_pre_mps;  // eq. 21
  if (v_pre_mps < 0.0) {
    branch = SpeedBound::kZero;
    v_exc = 0.0;
  } else if (v_pre_mps >= v_reach_mps) {
    branch = SpeedBound::kReach;
    v_exc = v_reach_mps;
  }
  if (bound != nullptr) *bound = branch;
  return v_exc;
}

double SafeStoppingSpeed(double gap_m, const PlannerConfig& config) {
  return std::sqrt(2.0 * config.comfort_decel_mps2 * std::max(gap_m, 0.0));
}

SpeedResult PlanSpeed(const SpeedQuery& query, const PlannerConfig& config) {
  const double v = query.ego_speed_mps;
  SpeedResult r;
  r.d_brake_m = BrakingDistance(v, config);
  r.d_safe_m = SafeDistance(v, config);
  r.d_pose_m = query.d_pose_m;
  r.d_reach_m = ReachDistance(v, config);
  // Eq. 16: every case that applies proposes a speed; the lowest binds. The free speed always
  // applies, so the road limit holds in every case.
  r.v_n_mps = FreeSpeed(v, query.d_pose_m, query.speed_limit_mps, config);
  r.v_pre_mps = r.v_n_mps;
  r.speed_case = SpeedCase::kFree;
  const auto propose = [&](double value, SpeedCase speed_case) {
    if (value < r.v_pre_mps) {
      r.v_pre_mps = value;
      r.speed_case = speed_case;
    }
  };
  if (query.blocked) {
    if (query.obstacle_is_lead) {
      r.v_platoon_mps =
          PlatoonSpeed(v, query.obstacle_speed_mps, query.obstacle_distance_m, config);
      propose(*r.v_platoon_mps, SpeedCase::kFollowing);
    } else {
      r.v_obs_mps = ObstacleSpeed(v, query.obstacle_distance_m, config);
      propose(*r.v_obs_mps, SpeedCase::kObstacle);
    }
    r.v_safe_mps = SafeStoppingSpeed(query.obstacle_distance_m - config.d_buffer_m, config);
  }
  if (query.stop_distance_m) {
    r.v_stop_mps = StopSpeed(*query.stop_distance_m, config);
    propose(*r.v_stop_mps, SpeedCase::kStop);
    r.v_safe_mps = std::min(
        r.v_safe_mps, SafeStoppingSpeed(*query.stop_distance_m - config.stop_offset_m, config));
  }
  r.v_reach_mps = ReachableSpeed(v, query.speed_limit_mps, config);
  r.v_exc_mps = BoundSpeed(r.v_pre_mps, r.v_reach_mps, &r.bound);
  r.safe_cap_active = r.v_safe_mps < r.v_exc_mps;
  r.target_speed_mps = std::min(r.v_exc_mps, r.v_safe_mps);
  return r;
}

}  // namespace jointsim::planning

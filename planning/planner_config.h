#pragma once
// Parameters of the local motion planner (paper section "Motion Planner", eqs. 9-22 and
// Algorithms 1-2). One aggregate with in-class defaults; units in the names, frames in comments.
//
// Equation numbers follow the project's convention (DESIGN.md): eq. 9 waypoints to the ego
// frame, 10 waypoint list, 11 braking distance, 12 waypoint count, 13 resampled list,
// 14 velocity extension, 15 bounding lines, 16 speed cases, 17 free speed v_n, 18 obstacle
// speed v_obs, 19 safe distance, 20 platoon speed, 21 bounded speed v_exc, 22 reachable speed.
// (paper.tex as compiled numbers these 5-18; the labels are eqn:wp_transform ...
// eqn:speed_reachable in the same order.)

namespace jointsim::planning {

struct PlannerConfig {
  // --- Waypoints (eqs. 9-12) ---
  double mu = 0.35;     ///< friction coefficient (paper)
  double g_mps2 = 9.8;  ///< gravitational acceleration (paper)
  /// true: d_brake = v^2 / (2 mu g) (the physics); false: v / (2 mu g) as the paper prints eq. 11.
  bool braking_distance_squared = true;
  double waypoint_spacing_m = 2.0;  ///< d_wp, the global route's waypoint spacing (paper)
  /// f_safe of eq. 12. 1.5 sees half as far again as the braking distance: room for the
  /// approach speed of eq. 18 to act before d_safe is reached.
  double f_safe = 1.5;
  /// d = max(d_brake, min_horizon_m). At low speed d_brake is a few metres; 30 m keeps vehicles
  /// ahead visible (car following needs them beyond d_safe).
  double min_horizon_m = 30.0;
  /// Start the path at the ego origin (the paper: "the path starting from the frame origin"),
  /// so the spline leads from the ego onto the route.
  bool path_starts_at_ego = true;
  /// Leading route waypoints less than this far ahead of the ego (ego-frame x) are dropped:
  /// next to the origin they would make the spline hook sideways or double back.
  double min_first_waypoint_gap_m = 0.5;

  // --- B-spline (eq. 13) ---
  double resample_step_m = 0.5;  ///< t_s, arc length between resampled points (paper)
  /// Dense evaluation step of the spline parameter; the chord sag at 0.1 m is under 0.2 mm at
  /// a 10 m radius, far inside the 1 cm spacing tolerance.
  double spline_eval_step_m = 0.1;

  // --- Collision check (eqs. 14-15, Algorithms 1-2) ---
  /// t_est: how far ahead an obstacle's motion is swept. 2 s: a car crossing at 8 m/s is seen
  /// 16 m before it reaches the path, enough for the ego to stop from 11 m/s.
  double t_est_s = 2.0;
  double ego_length_m = 4.69;     ///< Tesla Model 3
  double ego_width_m = 1.85;      ///< Tesla Model 3
  double lateral_margin_m = 0.3;  ///< added to half the ego width for the side lines
  /// A blocking obstacle is a lead vehicle (car following) when it moves faster than this ...
  double lead_min_speed_mps = 0.5;
  /// ... and its direction of motion is within this angle of the path heading at the cut.
  double same_direction_deg = 30.0;
  bool use_unconfirmed_obstacles = false;  ///< tracks not yet confirmed are ignored by default

  // --- Speed planning (eqs. 16-22) ---
  double dt_s = 0.05;       ///< Delta t, the control step (paper: 50 ms)
  double d_buffer_m = 5.0;  ///< d_buffer of eq. 19: the least gap from the ego's front bumper
  double v_appr_mps = 3.0;  ///< v_appr of eq. 18, the approach speed at d_obs = d_safe
  /// w of eq. 20. The paper multiplies by Delta t, so the effective gain is w * dt_s = 0.3 1/s:
  /// a 10 m distance error changes the target by 3 m/s. (w = 1 would give 0.05 1/s, too weak
  /// to close a gap within a traffic-light cycle.)
  double w_platoon = 6.0;
  double a_max_mps2 = 2.5;  ///< a_max of eq. 22 (paper)
  double v_init_mps = 6.0;  ///< v_init of eq. 22, the launch speed (paper)
  /// Largest comfortable braking: the final target never exceeds sqrt(2 b (d - d_buffer)).
  /// 2.0 m/s^2 stays within what CARLA's PID delivers with its normal brake limit (0.3 of full
  /// braking, about 2.4 m/s^2), so the ego really stops d_buffer short of what blocks it.
  double comfort_decel_mps2 = 2.0;
  /// Deceleration of the stop profile toward a stop line or the route's end.
  double stop_decel_mps2 = 2.0;
  /// A stop is made with the ego origin this far before the stop line: half the ego length
  /// (the front bumper) plus 1 m.
  double stop_offset_m = 3.35;

  /// d_pose of eq. 17. true: the end of the collision-free path (the farthest pose the ego may
  /// drive to). false: the look-ahead target pose below. With the look-ahead (3 m at rest),
  /// v_n = v + 0.15 m/s from standstill and the launch speed v_init of eq. 22 never acts; toward
  /// the path end v_n exceeds v_reach on a free road, so the ego launches at v_init and then
  /// gains a_max dt per step, as eqs. 21-22 intend.
  bool free_speed_toward_path_end = true;

  // --- Target pose ---
  double lookahead_min_m = 3.0;   ///< target pose look-ahead: max(lookahead_min_m, ...
  double lookahead_time_s = 0.9;  ///< ... lookahead_time_s * v)
};

}  // namespace jointsim::planning

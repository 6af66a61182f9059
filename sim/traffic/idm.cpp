#include "sim/traffic/idm.h"

#include <algorithm>
#include <cmath>

namespace jointsim::sim {

double IdmDesiredGap(const IdmConfig& idm, double speed_mps, double closing_speed_mps) {
  return idm.min_gap_m +
         std::max(0.0, speed_mps * idm.time_headway_s +
                           speed_mps * closing_speed_mps /
                               (2.0 * std::sqrt(idm.max_accel_mps2 * idm.comfort_decel_mps2)));
}

double IdmAcceleration(const IdmConfig& idm, double speed_mps, double desired_speed_mps,
                       double gap_m, double leader_speed_mps) {
  const double v0 = std::max(desired_speed_mps, kIdmMinDesiredSpeedMps);
  const double free_term = std::pow(std::max(speed_mps, 0.0) / v0, idm.exponent);
  if (!std::isfinite(gap_m)) return idm.max_accel_mps2 * (1.0 - free_term);
  const double s_star = IdmDesiredGap(idm, speed_mps, speed_mps - leader_speed_mps);
  const double s = std::max(gap_m, kIdmMinGapM);
  return idm.max_accel_mps2 * (1.0 - free_term - (s_star / s) * (s_star / s));
}

double ScriptedAcceleration(const SpeedScript& script, double speed_mps, double dt_s) {
  const double dv = script.target_speed_mps - speed_mps;
  return dv >= 0.0 ? std::min(script.accel_mps2, dv / dt_s)
                   : std::max(-script.decel_mps2, dv / dt_s);
}

double SlowDownAcceleration(double speed_mps, double cap_mps, double distance_m) {
  return (cap_mps * cap_mps - speed_mps * speed_mps) /
         (2.0 * std::max(distance_m, kMinSlowDownDistanceM));
}

}  // namespace jointsim::sim

#pragma once
// The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000).

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/scenario/scenario.h"

namespace jointsim::sim {

/// No vehicle ahead: gap_m = kNoLeader.
constexpr double kNoLeader = std::numeric_limits<double>::infinity();

/// dv/dt = a [1 - (v/v0)^delta - (s*(v, dv)/s)^2],  s* = s0 + max(0, v T + v dv / (2 sqrt(a b))).
/// gap_m is bumper to bumper; leader_speed_mps is the leader's speed along our path.
inline double IdmAcceleration(const IdmConfig& idm, double speed_mps, double desired_speed_mps,
                              double gap_m, double leader_speed_mps) {
  const double v0 = std::max(desired_speed_mps, 0.1);
  const double free_term = std::pow(std::max(speed_mps, 0.0) / v0, idm.exponent);
  if (!std::isfinite(gap_m)) return idm.max_accel_mps2 * (1.0 - free_term);
  const double closing = speed_mps - leader_speed_mps;
  const double s_star =
      idm.min_gap_m +
      std::max(0.0, speed_mps * idm.time_headway_s +
                        speed_mps * closing /
                            (2.0 * std::sqrt(idm.max_accel_mps2 * idm.comfort_decel_mps2)));
  const double s = std::max(gap_m, 0.05);
  return idm.max_accel_mps2 * (1.0 - free_term - (s_star / s) * (s_star / s));
}

}  // namespace jointsim::sim

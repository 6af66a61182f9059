#pragma once
// Car following: the Intelligent Driver Model (Treiber, Hennecke, Helbing 2000), written once,
// and the other accelerations that bind an NPC driver beside it (a scripted speed, a slower
// lane ahead). Free functions of plain numbers: nothing here remembers anything.

#include <limits>

#include "sim/traffic/traffic_config.h"

namespace jointsim::sim {

/// No vehicle ahead: gap_m = kNoLeader.
constexpr double kNoLeader = std::numeric_limits<double>::infinity();

/// Floor of the desired speed v0: keeps v / v0 finite when the target speed is 0 (a scripted
/// stop), m/s.
constexpr double kIdmMinDesiredSpeedMps = 0.1;
/// Floor of the gap s: keeps (s* / s)^2 finite when vehicles touch, m (5 cm: far below any
/// gap the model holds, so it only matters at contact).
constexpr double kIdmMinGapM = 0.05;

/// The desired gap of the IDM (Treiber et al. 2000, eq. 2):
/// s*(v, dv) = s0 + max(0, v T + v dv / (2 sqrt(a b))), dv = closing_speed_mps (ours minus the
/// leader's). With dv = v it is the gap a driver wants to a standing obstacle: the range within
/// which a stop line starts to bind.
double IdmDesiredGap(const IdmConfig& idm, double speed_mps, double closing_speed_mps);

/// The IDM acceleration (Treiber et al. 2000, eq. 1): dv/dt = a [1 - (v/v0)^delta - (s*/s)^2].
/// gap_m is bumper to bumper (kNoLeader: free road); leader_speed_mps is the leader's speed
/// along our path.
double IdmAcceleration(const IdmConfig& idm, double speed_mps, double desired_speed_mps,
                       double gap_m, double leader_speed_mps);

/// A scripted speed: reach target_speed with the given acceleration or deceleration, then hold
/// it (car following still applies, so a scripted car does not drive into its own leader).
struct SpeedScript {
  double target_speed_mps = 0.0;
  double accel_mps2 = 1.5;  ///< a gentle start, as the IDM's default a
  double decel_mps2 = 3.0;  ///< a firm but ordinary stop
};

/// The acceleration that follows a speed script over one step of dt_s: the script's
/// acceleration (or deceleration) toward the target, but no more than reaches it in the step.
double ScriptedAcceleration(const SpeedScript& script, double speed_mps, double dt_s);

/// The constant acceleration that brings speed_mps down to cap_mps over distance_m (v^2 = v0^2
/// + 2 a d), the distance floored at kMinSlowDownDistanceM. Meant for speed_mps > cap_mps.
double SlowDownAcceleration(double speed_mps, double cap_mps, double distance_m);
/// 1 m: a driver already at (or past) a lower cap's start brakes hard but finitely.
constexpr double kMinSlowDownDistanceM = 1.0;

}  // namespace jointsim::sim

#pragma once
// The traffic's parameters as plain config structs (read from YAML in sim/scenario only).
// A leaf header: it includes nothing but the standard library, so sim/scenario/scenario.h
// may include it without pulling the traffic module in.

#include <string>
#include <vector>

namespace jointsim::sim {

/// Intelligent Driver Model parameters (Treiber et al. 2000).
struct IdmConfig {
  double time_headway_s = 1.5;      ///< T
  double min_gap_m = 2.0;           ///< s0, bumper to bumper at standstill
  double max_accel_mps2 = 1.5;      ///< a
  double comfort_decel_mps2 = 2.5;  ///< b
  double exponent = 4.0;            ///< delta
};

struct TrafficConfig {
  int vehicles = 50;  ///< NPCs, not counting the ego
  /// Vehicle models drawn uniformly per NPC (names from the vehicle table).
  std::vector<std::string> models = {"sedan", "hatchback", "suv", "van", "truck"};
  double speed_factor_min = 0.85;  ///< desired speed = factor × posted limit, factor uniform
  double speed_factor_max = 1.0;
  double spawn_gap_m = 15.0;  ///< minimum centre distance between spawned vehicles on a lane
  IdmConfig idm;
};

}  // namespace jointsim::sim

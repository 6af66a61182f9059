#pragma once
// The scenario the traffic, world and lidar tests and benchmarks build in code: a preset town
// with NPC traffic and the default (planner-driven) ego. One builder, so tests and benchmarks
// measure the same scene.

#include <string>

#include "sim/scenario/scenario.h"

namespace jointsim::sim::testing {

inline Scenario TrafficScenario(const std::string& name, const std::string& town, int vehicles,
                                uint64_t seed, double duration_s) {
  Scenario sc;
  sc.name = name;
  sc.source_path = name + ".yaml";
  sc.seed = seed;
  sc.duration_s = duration_s;
  sc.town.preset = town;
  sc.traffic.vehicles = vehicles;
  return sc;
}

}  // namespace jointsim::sim::testing

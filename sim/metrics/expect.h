#pragma once
// The scenario's `expect:` bounds checked against metrics.json (DESIGN.md: exit status 1 when a
// bound fails).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace jointsim::sim {

struct ExpectVerdict {
  ExpectBound bound;
  bool passed = false;
  std::string value;  ///< the metric as text ("null" when it had no samples)
};

/// Throws ScenarioError for an expect key that names no metric (checked before the run,
/// against the metrics of a run with no ticks, which has every key).
void CheckExpectKeys(const Scenario& scenario, const nlohmann::ordered_json& metrics);

std::vector<ExpectVerdict> EvaluateExpect(const Scenario& scenario,
                                          const nlohmann::ordered_json& metrics);

}  // namespace jointsim::sim

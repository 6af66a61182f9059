#include "sim/metrics/expect.h"

#include "sim/metrics/run_metrics.h"

namespace jointsim::sim {

void CheckExpectKeys(const Scenario& scenario, const nlohmann::ordered_json& metrics) {
  for (const ExpectBound& b : scenario.expect) {
    const auto* value = FindMetric(metrics, b.metric);
    if (value == nullptr || !(value->is_number() || value->is_null())) {
      throw MakeScenarioError(scenario, "expect." + b.metric,
                              "no numeric metric '" + b.metric + "' in metrics.json");
    }
  }
}

std::vector<ExpectVerdict> EvaluateExpect(const Scenario& scenario,
                                          const nlohmann::ordered_json& metrics) {
  std::vector<ExpectVerdict> verdicts;
  for (const ExpectBound& b : scenario.expect) {
    ExpectVerdict v;
    v.bound = b;
    const auto* value = FindMetric(metrics, b.metric);
    if (value != nullptr && value->is_number()) {
      const double x = value->get<double>();
      v.value = value->dump();
      v.passed = (!b.min || x >= *b.min) && (!b.max || x <= *b.max);
    } else {
      v.value = "null";
      v.passed = false;  // a bound on a figure with no samples cannot be shown to hold
    }
    verdicts.push_back(v);
  }
  return verdicts;
}

}  // namespace jointsim::sim

#pragma once
// report.md: the run's tables in Markdown.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/metrics/expect.h"

namespace jointsim::sim {

/// metrics.json and timings.json as tables, with the facts of the scenario that metrics.json
/// does not hold (the planner's perception source) and the `expect:` verdicts. scripts/report.py
/// reads these two back from report.md and rebuilds every other cell from the JSON files;
/// ctest report_md_html_agree checks that the two agree byte for byte.
std::string ReportMarkdown(const nlohmann::ordered_json& metrics,
                           const nlohmann::ordered_json& timings, const Scenario& scenario,
                           const std::vector<ExpectVerdict>& verdicts);

}  // namespace jointsim::sim

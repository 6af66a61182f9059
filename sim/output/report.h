#pragma once
// report.md: the run's tables in Markdown.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/metrics/expect.h"

namespace jointsim::sim {

std::string ReportMarkdown(const nlohmann::ordered_json& metrics,
                           const nlohmann::ordered_json& timings,
                           const std::vector<ExpectVerdict>& verdicts);

}  // namespace jointsim::sim

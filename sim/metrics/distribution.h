#pragma once
// Summaries of a sample series, as METRICS.md reports them (nearest-rank percentiles).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace jointsim::sim {

/// Nearest-rank percentile (q in [0, 1]) of unsorted samples; NaN when empty.
double Percentile(std::vector<double> samples, double q);

/// {"samples", "min", "p5", "mean", "p50", "p95", "max"} with the unit appended to each value key
/// ("min_m"); values are null when there are no samples.
nlohmann::ordered_json Summary(const std::vector<double>& samples, const std::string& unit);

/// Counts per bin of width bin_m starting at 0 (the last bin holds everything beyond).
std::vector<int> Histogram(const std::vector<double>& samples, double bin_m, int bins);

}  // namespace jointsim::sim

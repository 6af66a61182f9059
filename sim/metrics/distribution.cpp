#include "sim/metrics/distribution.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace jointsim::sim {

double Percentile(std::vector<double> samples, double q) {
  if (samples.empty()) return NAN;
  std::sort(samples.begin(), samples.end());
  const auto rank = static_cast<size_t>(std::ceil(q * static_cast<double>(samples.size())));
  return samples[std::clamp<size_t>(rank, 1, samples.size()) - 1];
}

nlohmann::ordered_json Summary(const std::vector<double>& samples, const std::string& unit) {
  nlohmann::ordered_json j;
  j["samples"] = samples.size();
  const auto put = [&](const std::string& key, double value) {
    j[key + "_" + unit] =
        samples.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(value);
  };
  const double mean = samples.empty() ? 0.0
                                      : std::accumulate(samples.begin(), samples.end(), 0.0) /
                                            static_cast<double>(samples.size());
  put("min", Percentile(samples, 0.0));
  put("p5", Percentile(samples, 0.05));
  put("mean", mean);
  put("p50", Percentile(samples, 0.50));
  put("p95", Percentile(samples, 0.95));
  put("max", Percentile(samples, 1.0));
  return j;
}

std::vector<int> Histogram(const std::vector<double>& samples, double bin_m, int bins) {
  std::vector<int> counts(static_cast<size_t>(bins), 0);
  for (double x : samples) {
    const int b = std::clamp(static_cast<int>(std::floor(x / bin_m)), 0, bins - 1);
    ++counts[static_cast<size_t>(b)];
  }
  return counts;
}

}  // namespace jointsim::sim

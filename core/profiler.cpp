#include "core/profiler.h"

#include <algorithm>
#include <cmath>

namespace jointsim::core {

int StageProfiler::AddStage(std::string name) {
  names_.push_back(std::move(name));
  series_.emplace_back();
  totals_ms_.push_back(0.0);
  return static_cast<int>(names_.size()) - 1;
}

namespace {
// Nearest-rank percentile of sorted data.
double Percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
}
}  // namespace

std::vector<StageStats> StageProfiler::Stats() const {
  std::vector<StageStats> out;
  for (size_t i = 0; i < names_.size(); ++i) {
    std::vector<double> sorted = series_[i].Load();
    std::sort(sorted.begin(), sorted.end());
    StageStats s;
    s.name = names_[i];
    s.samples = sorted.size();
    s.total_ms = totals_ms_[i];
    s.mean_ms = sorted.empty() ? 0.0 : s.total_ms / static_cast<double>(sorted.size());
    s.p50_ms = Percentile(sorted, 0.50);
    s.p99_ms = Percentile(sorted, 0.99);
    s.max_ms = sorted.empty() ? 0.0 : sorted.back();
    out.push_back(s);
  }
  return out;
}

}  // namespace jointsim::core

#include "sim/output/tick_timings.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace jointsim::sim {

TickTimingsWriter::TickTimingsWriter(int64_t ticks) : reserved_ticks_(ticks) {
  ticks_.reserve(static_cast<size_t>(ticks));
  times_s_.reserve(static_cast<size_t>(ticks));
}

void TickTimingsWriter::Append(int64_t tick, double time_s, const core::StageProfiler& profiler) {
  constexpr float kNotRun = std::numeric_limits<float>::quiet_NaN();
  const auto stages = static_cast<size_t>(profiler.stage_count());
  while (columns_ms_.size() < stages) {
    columns_ms_.emplace_back(ticks_.size(), kNotRun);
    columns_ms_.back().reserve(static_cast<size_t>(reserved_ticks_));
    samples_seen_.push_back(0);
  }
  ticks_.push_back(tick);
  times_s_.push_back(time_s);
  for (size_t k = 0; k < stages; ++k) {
    const auto& series = profiler.series(static_cast<int>(k));
    float ms = kNotRun;
    if (series.size() > samples_seen_[k]) {
      double sum = 0.0;
      for (size_t i = samples_seen_[k]; i < series.size(); ++i) sum += series[i];
      ms = static_cast<float>(sum);
      samples_seen_[k] = series.size();
    }
    columns_ms_[k].push_back(ms);
  }
}

std::string TickTimingsWriter::Csv(const core::StageProfiler& profiler) const {
  std::string csv = "tick,time_s";
  for (size_t k = 0; k < columns_ms_.size(); ++k) csv += "," + profiler.name(static_cast<int>(k));
  csv += '\n';
  csv.reserve(csv.size() + ticks_.size() * (16 + 9 * columns_ms_.size()));
  char cell[32];
  for (size_t t = 0; t < ticks_.size(); ++t) {
    std::snprintf(cell, sizeof cell, "%lld,%.2f", static_cast<long long>(ticks_[t]), times_s_[t]);
    csv += cell;
    for (const auto& column : columns_ms_) {
      csv += ',';
      if (std::isnan(column[t])) continue;
      std::snprintf(cell, sizeof cell, "%.4f", static_cast<double>(column[t]));
      csv += cell;
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace jointsim::sim

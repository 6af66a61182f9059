#include "sim/output/tick_timings.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace jointsim::sim {

void TickTimingsWriter::Append(int64_t tick, double time_s, const core::StageProfiler& profiler) {
  constexpr float kNotRun = std::numeric_limits<float>::quiet_NaN();
  const auto stages = static_cast<size_t>(profiler.stage_count());
  while (columns_ms_.size() < stages) {
    columns_ms_.emplace_back();
    for (size_t t = 0; t < ticks_.size(); ++t) columns_ms_.back().push_back(kNotRun);
    seen_.push_back({});
  }
  ticks_.push_back(tick);
  times_s_.push_back(time_s);
  for (size_t k = 0; k < stages; ++k) {
    const int stage = static_cast<int>(k);
    float ms = kNotRun;
    if (profiler.samples(stage) > seen_[k].samples) {
      ms = static_cast<float>(profiler.total_ms(stage) - seen_[k].total_ms);
      seen_[k] = {profiler.samples(stage), profiler.total_ms(stage)};
    }
    columns_ms_[k].push_back(ms);
  }
}

void TickTimingsWriter::WriteCsv(std::ostream& out, const core::StageProfiler& profiler) const {
  out << "tick,time_s";
  for (size_t k = 0; k < columns_ms_.size(); ++k) out << ',' << profiler.name(static_cast<int>(k));
  out << '\n';
  const std::vector<int64_t> ticks = ticks_.Load();
  const std::vector<double> times_s = times_s_.Load();
  std::vector<std::vector<float>> columns;
  for (const auto& column : columns_ms_) columns.push_back(column.Load());
  std::string row;
  char cell[32];
  for (size_t t = 0; t < ticks.size(); ++t) {
    std::snprintf(cell, sizeof cell, "%lld,%.2f", static_cast<long long>(ticks[t]), times_s[t]);
    row = cell;
    for (const auto& column : columns) {
      row += ',';
      if (std::isnan(column[t])) continue;
      std::snprintf(cell, sizeof cell, "%.4f", static_cast<double>(column[t]));
      row += cell;
    }
    row += '\n';
    out << row;
  }
}

}  // namespace jointsim::sim

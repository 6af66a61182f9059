#pragma once
// timings.csv: every stage's wall time in every tick (ms), for the "time per tick over the run"
// figure. Like timings.json it holds wall-clock figures, so it never reaches metrics.json or
// trace.csv and is not part of any determinism check.

#include <string>
#include <vector>

#include "core/profiler.h"

namespace jointsim::sim {

class TickTimingsWriter {
 public:
  /// Reserves room for the whole run so recording does not reallocate per tick.
  explicit TickTimingsWriter(int64_t ticks);
  /// Takes what each stage recorded since the last call as the time of this tick (the sum when a
  /// stage ran more than once, nothing when it did not run). Stages added to the profiler after
  /// the first call get a column too, empty for the ticks before.
  void Append(int64_t tick, double time_s, const core::StageProfiler& profiler);
  /// Header `tick,time_s,<stage>...`, one row per tick, empty cells where a stage did not run.
  std::string Csv(const core::StageProfiler& profiler) const;

 private:
  int64_t reserved_ticks_;
  std::vector<int64_t> ticks_;
  std::vector<double> times_s_;
  std::vector<size_t> samples_seen_;            ///< per stage
  std::vector<std::vector<float>> columns_ms_;  ///< per stage, NaN where it did not run
};

}  // namespace jointsim::sim

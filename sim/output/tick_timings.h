#pragma once
// timings.csv: every stage's wall time in every tick (ms), for the "time per tick over the run"
// figure. Like timings.json it holds wall-clock figures, so it never reaches metrics.json or
// trace.csv and is not part of any determinism check. The columns are kept on disk
// (core/spool.h) until the file is written.

#include <cstdint>
#include <ostream>
#include <vector>

#include "core/profiler.h"
#include "core/spool.h"

namespace jointsim::sim {

class TickTimingsWriter {
 public:
  /// Takes what each stage recorded since the last call as the time of this tick (the sum when a
  /// stage ran more than once, nothing when it did not run). Stages added to the profiler after
  /// the first call get a column too, empty for the ticks before.
  void Append(int64_t tick, double time_s, const core::StageProfiler& profiler);
  /// Header `tick,time_s,<stage>...`, one row per tick, empty cells where a stage did not run.
  void WriteCsv(std::ostream& out, const core::StageProfiler& profiler) const;

 private:
  struct Seen {
    size_t samples = 0;
    double total_ms = 0.0;
  };
  core::SpooledVector<int64_t> ticks_;
  core::SpooledVector<double> times_s_;
  std::vector<Seen> seen_;                              ///< per stage, at the last Append
  std::vector<core::SpooledVector<float>> columns_ms_;  ///< per stage, NaN where it did not run
};

}  // namespace jointsim::sim

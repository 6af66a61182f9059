#pragma once
// Per-stage wall-clock profile of the tick loop, as in Box2D's b2Profile: each stage is timed
// into its own series (kept on disk, core/spool.h, so a long run's memory stays flat);
// statistics are computed once at the end. Timings never reach deterministic outputs.

#include <chrono>
#include <string>
#include <vector>

#include "core/spool.h"

namespace jointsim::core {

struct StageStats {
  std::string name;
  size_t samples = 0;
  double mean_ms = 0.0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  double total_ms = 0.0;
};

class StageProfiler {
 public:
  /// Registers a stage and returns its index; call at set-up, not per tick.
  int AddStage(std::string name);
  void Record(int stage, double ms) {
    const auto k = static_cast<size_t>(stage);
    series_[k].push_back(ms);
    totals_ms_[k] += ms;
  }
  std::vector<StageStats> Stats() const;
  int stage_count() const { return static_cast<int>(names_.size()); }
  const std::string& name(int stage) const { return names_[static_cast<size_t>(stage)]; }
  /// How many samples a stage has so far, and their sum (ms).
  size_t samples(int stage) const { return series_[static_cast<size_t>(stage)].size(); }
  double total_ms(int stage) const { return totals_ms_[static_cast<size_t>(stage)]; }

 private:
  std::vector<std::string> names_;
  std::vector<SpooledVector<double>> series_;
  std::vector<double> totals_ms_;
};

/// Times a scope into one stage of a profiler.
class ScopedStageTimer {
 public:
  ScopedStageTimer(StageProfiler& profiler, int stage)
      : profiler_(profiler), stage_(stage), start_(std::chrono::steady_clock::now()) {}
  ~ScopedStageTimer() {
    const auto end = std::chrono::steady_clock::now();
    profiler_.Record(stage_, std::chrono::duration<double, std::milli>(end - start_).count());
  }
  ScopedStageTimer(const ScopedStageTimer&) = delete;
  ScopedStageTimer& operator=(const ScopedStageTimer&) = delete;

 private:
  StageProfiler& profiler_;
  int stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace jointsim::core

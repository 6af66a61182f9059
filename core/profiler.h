#pragma once
// Per-stage wall-clock profile of the tick loop, as in Box2D's b2Profile: each stage is timed
// into its own series; statistics are computed once at the end. Timings never reach
// deterministic outputs.

#include <chrono>
#include <string>
#include <vector>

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
  /// Reserves room for this many samples per stage so recording never allocates.
  void Reserve(size_t ticks);
  void Record(int stage, double ms) { series_[static_cast<size_t>(stage)].push_back(ms); }
  std::vector<StageStats> Stats() const;
  int stage_count() const { return static_cast<int>(names_.size()); }
  const std::string& name(int stage) const { return names_[static_cast<size_t>(stage)]; }
  /// Every sample of a stage so far, in the order recorded (ms).
  const std::vector<double>& series(int stage) const { return series_[static_cast<size_t>(stage)]; }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> series_;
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

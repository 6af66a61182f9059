#pragma once
// The run's per-stage time series (timings.json, timings.csv): every Step's StepProfile recorded
// into a core::StageProfiler under fixed stage names, in the tick's order. Stages a run does not
// have (no lidar, no planner) are not registered; the renderer adds its own stages to the same
// profiler after these. Wall-clock only: nothing here reaches metrics.json or trace.csv.

#include <array>
#include <cstdint>
#include <span>

#include "core/profiler.h"
#include "sim/tick_record.h"

namespace jointsim::sim {

/// Which runs have a stage.
enum class StageNeeds : uint8_t { kAlways, kLidar, kLidarOrPlanner, kPlanner };

/// A StepProfile field and the stage name it is reported under.
struct StepStage {
  const char* name;
  double StepProfile::*ms;
  StageNeeds needs;
};

/// The StepProfile's scalar stages in the tick's order; the perception pipeline's own stages
/// ("perception.<stage>", lidar runs) follow "perception".
std::span<const StepStage> StepStages();

class RunProfile {
 public:
  RunProfile(bool has_lidar, bool has_planner);
  /// Adds a Step's stage times (stages a Step did not run, NaN, get no sample).
  void Record(const StepProfile& profile);
  core::StageProfiler& profiler() { return profiler_; }
  const core::StageProfiler& profiler() const { return profiler_; }

 private:
  core::StageProfiler profiler_;
  /// Per StepStages() entry, its profiler stage (-1: not in this run); then the pipeline's.
  std::array<int, 10> scalar_stages_{};
  std::array<int, perception::kStageCount> perception_stages_{};
};

}  // namespace jointsim::sim

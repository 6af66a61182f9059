#pragma once
// Everything a run makes of its records (DESIGN.md "Metrics and outputs"): the ego evaluation,
// metrics.json's figures, the detection evaluation, the stage profile, trace.csv and
// timings.csv rows, rendered frames and saved clouds — fed one TickRecord at a time, written
// once at the end, each file complete or absent.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/metrics/detection_eval.h"
#include "sim/metrics/ego_evaluation.h"
#include "sim/metrics/expect.h"
#include "sim/metrics/run_metrics.h"
#include "sim/output/run_profile.h"
#include "sim/output/tick_timings.h"
#include "sim/output/trace.h"
#include "sim/render/frame_recorder.h"
#include "sim/run.h"
#include "sim/world.h"

namespace jointsim::sim {

/// Every key metrics.json will have (the figures of a run with no ticks), for the expect check.
nlohmann::ordered_json MetricsSkeleton(const World& world);

class RunOutputs {
 public:
  /// Checks --save-clouds against the scenario (throws std::invalid_argument without a lidar)
  /// and sets up the renderer when frames are on.
  RunOutputs(const World& world, const RunOptions& options, std::filesystem::path dir);

  /// After each World::Step.
  void Consume(const World& world, const TickRecord& record);

  struct Summary {
    nlohmann::ordered_json metrics;
    nlohmann::ordered_json timings;
    std::vector<ExpectVerdict> verdicts;
  };
  /// A run stopped by a signal before its end (StopSignal): which, and the simulated time
  /// its outputs cover.
  struct Interruption {
    std::string signal;  ///< "SIGINT", "SIGTERM"
    double at_s = 0.0;
  };
  /// After the loop: encodes the videos, then writes metrics.json, trace.csv, timings.csv,
  /// detections.csv, timings.json and report.md into the output folder; an interrupted run
  /// says so in metrics.json ("interrupted") and report.md.
  Summary Finish(const World& world, double setup_s, double loop_s,
                 const std::optional<Interruption>& interrupted = std::nullopt);

 private:
  RunOptions options_;
  std::filesystem::path dir_;
  EgoEvaluator ego_evaluator_;
  RunMetrics metrics_;
  RunProfile profile_;
  std::unique_ptr<DetectionEvaluator> detection_;  ///< lidar runs
  std::unique_ptr<FrameRecorder> recorder_;        ///< rendering on
  TraceWriter trace_;
  TickTimingsWriter tick_timings_;
  std::vector<GroundTruthView> truth_;  ///< per-frame scratch
  std::vector<int> points_per_actor_;
};

}  // namespace jointsim::sim

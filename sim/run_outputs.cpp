#include "sim/run_outputs.h"

#include <stdexcept>
#include <utility>

#include "sim/common/atomic_file.h"
#include "sim/ego/ground_truth.h"
#include "sim/lidar/cloud_io.h"
#include "sim/output/report.h"
#include "sim/sensing/sensing.h"

#ifndef JOINTSIM_BUILD_INFO
#define JOINTSIM_BUILD_INFO "unknown"
#endif

namespace jointsim::sim {
namespace {

// The lidar's mount in the ego frame: detection ranges are measured from it.
Eigen::Vector2d LidarXy(const Scenario& scenario) {
  return {scenario.lidar.mount_x_m, scenario.lidar.mount_y_m};
}

nlohmann::ordered_json TimingsJson(const World& world, const core::StageProfiler& profiler,
                                   double setup_s, double loop_s, int threads) {
  nlohmann::ordered_json j;
  j["build"] = JOINTSIM_BUILD_INFO;
  j["threads"] = threads;
  // With a latency on 2+ threads a scan's perception runs beside the next scan: the stages
  // "lidar" and "perception" then overlap (LidarSensing::ScanAndPerceive).
  j["perception_beside_scan"] =
      world.sensing() != nullptr && world.sensing()->overlaps_perception();
  j["setup_s"] = setup_s;
  j["loop_wall_s"] = loop_s;
  j["simulated_s"] = world.time_s();
  j["real_time_factor"] = loop_s > 0.0 ? world.time_s() / loop_s : 0.0;
  nlohmann::ordered_json stages;
  for (const auto& s : profiler.Stats()) {
    stages[s.name] = {{"samples", s.samples},
                      {"mean_ms", s.mean_ms},
                      {"p50_ms", s.p50_ms},
                      {"p99_ms", s.p99_ms},
                      {"max_ms", s.max_ms}};
  }
  j["stages"] = stages;
  return j;
}

// The frame the lidar scanned this tick, against the vehicles' true state at the scan.
void EvaluateFrame(const World& world, const TickRecord& record, DetectionEvaluator& evaluator,
                   std::vector<GroundTruthView>& truth, std::vector<int>& points_per_actor) {
  const auto& vehicles = record.vehicles_sensed;
  points_per_actor.assign(vehicles.size(), 0);
  for (const LidarPoint& p : record.cloud) {
    if (p.actor_id > 0 && p.actor_id < static_cast<int>(vehicles.size()))
      ++points_per_actor[static_cast<size_t>(p.actor_id)];
  }
  truth.clear();
  const core::Pose2& T_world_ego = vehicles.front().T_world_vehicle;
  for (size_t i = 1; i < vehicles.size(); ++i) {
    const core::Obstacle o = GroundTruthObstacle(T_world_ego, vehicles[i], world.actors()[i]);
    truth.push_back({o.id, o.box, o.velocity_mps, points_per_actor[i]});
  }
  int64_t weather = 0, removed_weather = 0;
  for (const LidarPoint& p : record.cloud) weather += p.semantic == SemanticClass::kWeather;
  const std::span<const int32_t> removed = world.sensing()->pipeline().weather_removed();
  for (const int32_t i : removed) {
    const auto k = static_cast<size_t>(i);
    removed_weather +=
        k < record.cloud.size() && record.cloud[k].semantic == SemanticClass::kWeather;
  }
  evaluator.AddWeather(weather, static_cast<int64_t>(removed.size()), removed_weather);
  const int64_t frame = record.cloud_tick;
  evaluator.AddFrame(frame, static_cast<double>(frame) * record.dt_s, truth,
                     record.has_perception ? record.perceived : core::Obstacles{});
}

}  // namespace

nlohmann::ordered_json MetricsSkeleton(const World& world) {
  auto j = RunMetrics(world).ToJson(world);
  if (world.sensing()) j["detection"] = DetectionEvaluator(LidarXy(world.scenario())).ToJson();
  return j;
}

RunOutputs::RunOutputs(const World& world, const RunOptions& options, std::filesystem::path dir)
    : options_(options),
      dir_(std::move(dir)),
      ego_evaluator_(EgoEvaluationContextOf(world)),
      metrics_(world),
      profile_(world.sensing() != nullptr, world.planner_ego() != nullptr) {
  if (world.sensing()) detection_ = std::make_unique<DetectionEvaluator>(LidarXy(world.scenario()));
  if (!options_.save_clouds.empty()) {
    if (!world.sensing()) {
      throw std::invalid_argument(
          "--save-clouds needs the lidar: add a `lidar:` block (or --set 'lidar={}') or set "
          "perception.source to lidar");
    }
    std::filesystem::create_directories(dir_ / "clouds");
  }
  recorder_ = FrameRecorder::ForRun(world, profile_.profiler(), options_.render, dir_);
}

void RunOutputs::Consume(const World& world, const TickRecord& record) {
  const EgoEvaluation ego = ego_evaluator_.Evaluate(record);
  profile_.Record(record.profile);
  if (detection_) EvaluateFrame(world, record, *detection_, truth_, points_per_actor_);
  if (record.cloud_tick >= 0 && options_.save_clouds.Contains(record.cloud_tick))
    SaveCloud(CloudFrameStem(dir_, record.cloud_tick), record.cloud);
  metrics_.Record(record, ego);
  if (recorder_) recorder_->Record(world, record, ego);
  if (world.scenario().output.trace) {
    trace_.Append(MakeTraceRow(record, ego));
    tick_timings_.Append(world.tick(), world.time_s(), profile_.profiler());
  }
}

RunOutputs::Summary RunOutputs::Finish(const World& world, double setup_s, double loop_s,
                                       const std::optional<Interruption>& interrupted) {
  if (recorder_) recorder_->Finish(options_.quiet);
  const Scenario& scenario = world.scenario();
  Summary summary;
  summary.metrics = metrics_.ToJson(world);
  if (detection_) summary.metrics["detection"] = detection_->ToJson();
  if (interrupted) {
    summary.metrics["interrupted"] = {{"signal", interrupted->signal}, {"at_s", interrupted->at_s}};
  }
  summary.timings = TimingsJson(world, profile_.profiler(), setup_s, loop_s, options_.threads);
  summary.verdicts = EvaluateExpect(scenario, summary.metrics);

  std::filesystem::create_directories(dir_);
  WriteFileAtomically(dir_ / "metrics.json", summary.metrics.dump(2) + "\n");
  if (scenario.output.trace) {
    WriteFileAtomically(dir_ / "trace.csv", [this](std::ostream& out) { trace_.WriteCsv(out); });
    WriteFileAtomically(dir_ / "timings.csv", [this](std::ostream& out) {
      tick_timings_.WriteCsv(out, profile_.profiler());
    });
  }
  if (detection_) {
    WriteFileAtomically(dir_ / "detections.csv",
                        [this](std::ostream& out) { detection_->WriteCsv(out); });
  }
  WriteFileAtomically(dir_ / "timings.json", summary.timings.dump(2) + "\n");
  WriteFileAtomically(dir_ / "report.md",
                      ReportMarkdown(summary.metrics, summary.timings, scenario, summary.verdicts));
  return summary;
}

}  // namespace jointsim::sim

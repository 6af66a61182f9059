#include "sim/run.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "sim/ego/ground_truth.h"
#include "sim/lidar/cloud_io.h"
#include "sim/metrics/detection_eval.h"
#include "sim/metrics/ego_evaluation.h"
#include "sim/metrics/expect.h"
#include "sim/metrics/run_metrics.h"
#include "sim/output/atomic_file.h"
#include "sim/output/report.h"
#include "sim/output/run_profile.h"
#include "sim/output/tick_timings.h"
#include "sim/output/trace.h"
#include "sim/render/frame_recorder.h"
#include "sim/sensing/sensing.h"
#include "sim/world.h"

#ifndef JOINTSIM_BUILD_INFO
#define JOINTSIM_BUILD_INFO "unknown"
#endif

namespace jointsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

bool ShowProgress(const RunOptions& options) {
  const char* ci = std::getenv("CI");
  return !options.quiet && isatty(STDERR_FILENO) && (ci == nullptr || std::string(ci) != "true");
}

std::filesystem::path OutputDir(const Scenario& scenario, const RunOptions& options) {
  if (!options.out_dir.empty()) return options.out_dir;
  if (!scenario.output.dir.empty()) return scenario.output.dir;
  return std::filesystem::path("out") / scenario.name;
}

void CheckFinite(const World& world) {
  for (size_t i = 0; i < world.vehicles().size(); ++i) {
    const auto& T = world.vehicles()[i].T_world_vehicle;
    if (!std::isfinite(T.x_m) || !std::isfinite(T.y_m) || !std::isfinite(T.yaw_rad)) {
      throw std::runtime_error("vehicle " + std::to_string(i) + " has a non-finite pose at t = " +
                               std::to_string(world.time_s()) + " s");
    }
  }
}

nlohmann::ordered_json TimingsJson(const World& world, const core::StageProfiler& profiler,
                                   double setup_s, double loop_s, int threads) {
  nlohmann::ordered_json j;
  j["build"] = JOINTSIM_BUILD_INFO;
  j["threads"] = threads;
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

// The lidar's mount in the ego frame: detection ranges are measured from it.
Eigen::Vector2d LidarXy(const Scenario& scenario) {
  return {scenario.lidar.mount_x_m, scenario.lidar.mount_y_m};
}

// Every key metrics.json will have (the figures of a run with no ticks), for the expect check.
nlohmann::ordered_json MetricsSkeleton(const World& world) {
  auto j = RunMetrics(world).ToJson(world);
  if (world.sensing()) j["detection"] = DetectionEvaluator(LidarXy(world.scenario())).ToJson();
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
  const int64_t frame = record.cloud_tick;
  evaluator.AddFrame(frame, static_cast<double>(frame) * record.dt_s, truth,
                     record.has_perception ? record.perceived : core::Obstacles{});
}

}  // namespace

void ValidateScenario(const Scenario& scenario) {
  const World world(scenario);
  CheckExpectKeys(scenario, MetricsSkeleton(world));
}

int RunScenario(const Scenario& scenario, const RunOptions& options) {
  const auto setup_start = Clock::now();
  World world(scenario, options.threads);
  RunMetrics metrics(world);
  EgoEvaluator ego_evaluator(EgoEvaluationContextOf(world));
  RunProfile profile(world.total_ticks(), world.sensing() != nullptr,
                     world.planner_ego() != nullptr);
  CheckExpectKeys(scenario, MetricsSkeleton(world));
  std::unique_ptr<DetectionEvaluator> evaluator;
  if (world.sensing()) evaluator = std::make_unique<DetectionEvaluator>(LidarXy(scenario));
  std::vector<GroundTruthView> truth;
  std::vector<int> points_per_actor;
  const std::filesystem::path dir = OutputDir(scenario, options);
  const LidarSensing* sensing = world.sensing();
  if (!options.save_clouds.empty()) {
    if (!sensing) {
      throw std::invalid_argument(
          "--save-clouds needs the lidar: add a `lidar:` block (or --set 'lidar={}') or set "
          "perception.source to lidar");
    }
    std::filesystem::create_directories(dir / "clouds");
  }
  // null: no frames
  const auto recorder = FrameRecorder::ForRun(world, profile.profiler(), options.render, dir);
  TraceWriter trace(world.total_ticks());
  TickTimingsWriter tick_timings(world.total_ticks());
  const bool progress = ShowProgress(options);
  const auto loop_start = Clock::now();

  auto last_progress = loop_start;
  while (!world.done()) {
    const TickRecord& record = world.Step();
    CheckFinite(world);
    const EgoEvaluation ego = ego_evaluator.Evaluate(record);
    profile.Record(record.profile);
    if (evaluator) EvaluateFrame(world, record, *evaluator, truth, points_per_actor);
    if (sensing && options.save_clouds.Contains(record.cloud_tick)) {
      SaveCloud(CloudFrameStem(dir, record.cloud_tick), record.cloud);
    }
    metrics.Record(record, ego);
    if (recorder) recorder->Record(world, record, ego);
    if (scenario.output.trace) {
      trace.Append(MakeTraceRow(record, ego));
      tick_timings.Append(world.tick(), world.time_s(), profile.profiler());
    }
    if (progress && Clock::now() - last_progress > std::chrono::milliseconds(250)) {
      last_progress = Clock::now();
      const double wall = Seconds(last_progress - loop_start);
      std::fprintf(stderr, "\r[%s] t = %.1f / %.1f s  (%.1fx real time)   ", scenario.name.c_str(),
                   world.time_s(), scenario.duration_s, wall > 0 ? world.time_s() / wall : 0.0);
    }
  }
  const auto loop_end = Clock::now();
  if (progress) std::fprintf(stderr, "\r%*s\r", 70, "");
  if (recorder) recorder->Finish(options.quiet);

  auto metrics_json = metrics.ToJson(world);
  if (evaluator) metrics_json["detection"] = evaluator->ToJson();
  const auto timings = TimingsJson(world, profile.profiler(), Seconds(loop_start - setup_start),
                                   Seconds(loop_end - loop_start), options.threads);
  const auto verdicts = EvaluateExpect(scenario, metrics_json);

  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "metrics.json", metrics_json.dump(2) + "\n");
  if (scenario.output.trace) {
    WriteFileAtomically(dir / "trace.csv", trace.csv());
    WriteFileAtomically(dir / "timings.csv", tick_timings.Csv(profile.profiler()));
  }
  if (evaluator) WriteFileAtomically(dir / "detections.csv", evaluator->csv());
  WriteFileAtomically(dir / "timings.json", timings.dump(2) + "\n");
  WriteFileAtomically(dir / "report.md", ReportMarkdown(metrics_json, timings, verdicts));

  bool all_passed = true;
  for (const auto& v : verdicts) {
    if (!v.passed) {
      all_passed = false;
      std::fprintf(stderr, "expect failed: %s = %s (min %s, max %s)\n", v.bound.metric.c_str(),
                   v.value.c_str(), v.bound.min ? std::to_string(*v.bound.min).c_str() : "-",
                   v.bound.max ? std::to_string(*v.bound.max).c_str() : "-");
    }
  }
  if (!options.quiet) {
    std::printf("%s: %.1f s simulated in %.2f s (%.1fx real time), state_hash %s\n",
                scenario.name.c_str(), world.time_s(), Seconds(loop_end - loop_start),
                timings["real_time_factor"].get<double>(),
                metrics_json["state_hash"].get<std::string>().c_str());
    std::printf("outputs: %s/{metrics.json,trace.csv,timings.json,report.md}\n", dir.c_str());
  }
  return all_passed ? 0 : 1;
}

}  // namespace jointsim::sim

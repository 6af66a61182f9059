// Perception pipeline time per frame (one thread, and 1 and 2 for the town01 clouds), on two
// sets of clouds:
//  - Town: the perception tests' synthetic street (tests/perception/synthetic_scene.h) with 50
//    vehicles, buildings, fences, poles and trees, a default HDL-64E scan, the ego at 6 m/s;
//  - Town01Lidar: the clouds the simulator's own Embree lidar recorded in town01 with 50 NPCs
//    (the CI lidar scenario's scene, tests/sim/traffic_scenario.h), the planner-driven ego's
//    speed and yaw rate with each, processed in order as in the closed loop.
// Reports the mean and p99 of every stage over the frames as counters (ms), and the stage's
// share of the total. BM_PerceptionRealism: the pipeline with de-skew and the weather filter on
// the realistic sensor's clouds against the pipeline before them on the idealised sensor's
// (with the realism pipeline's mean time per stage).

#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "../perception/synthetic_scene.h"
#include "perception/pipeline.h"
#include "sim/sensing/sensing.h"
#include "sim/world.h"
#include "tests/sim/traffic_scenario.h"

namespace jointsim::perception {
namespace {

constexpr int kFrames = 100;
constexpr double kDt = 0.05;
constexpr double kEgoSpeed = 6.0;

// The HDL-64E at 20 Hz with a 10 % drop-out: ~57k returns per frame in this street.
test::LidarSpec BenchLidar() {
  test::LidarSpec spec;
  spec.dropout = 0.1;
  return spec;
}

struct Frames {
  std::vector<core::PointCloud> clouds;
  std::vector<double> speeds_mps, yaw_rates_radps;
  double mean_points = 0.0;
  void Add(core::PointCloud cloud, double speed_mps, double yaw_rate_radps) {
    clouds.push_back(std::move(cloud));
    speeds_mps.push_back(speed_mps);
    yaw_rates_radps.push_back(yaw_rate_radps);
  }
  void Finish() {
    for (const auto& c : clouds)
      mean_points += static_cast<double>(c.size()) / static_cast<double>(clouds.size());
  }
};

const Frames& TownFrames() {
  static const Frames frames = [] {
    Frames f;
    const test::Scene scene = test::MakeTownScene(1);
    for (int k = 0; k < kFrames; ++k) {
      const double t = k * kDt;
      const core::Pose2 T_world_ego{kEgoSpeed * t, -1.75, 0.0};
      f.Add(test::ScanScene(scene, T_world_ego, t, BenchLidar(), static_cast<uint64_t>(k)),
            kEgoSpeed, 0.0);
    }
    f.Finish();
    return f;
  }();
  return frames;
}

// 10 s of the closed loop in town01 (after a 5 s start), one cloud per tick as the lidar
// produced it, with the ego's speed and yaw rate the pipeline received; `adjust` changes the
// scenario (the sensor's effects) first.
template <typename Adjust>
Frames RecordTown01(const Adjust& adjust) {
  sim::Scenario sc = sim::testing::TrafficScenario("perception_bench", "town01", 50, 7, 15.0);
  sc.perception.source = sim::PerceptionSource::kLidar;
  adjust(sc);
  sim::World world(sc, 2);
  Frames f;
  while (!world.done()) {
    world.Step();
    if (world.time_s() <= 5.0) continue;
    core::PointCloud cloud;
    sim::ToPerceptionCloud(world.sensing()->cloud(), sc.lidar.motion_distortion ? sc.dt_s : 0.0,
                           cloud);
    const auto& ego = world.planner_ego()->state();
    f.Add(std::move(cloud), ego.speed_mps, ego.yaw_rate_radps);
  }
  f.Finish();
  return f;
}

// The default sensor (the spin, materials, clear air).
const Frames& Town01LidarFrames() {
  static const Frames frames = RecordTown01([](sim::Scenario&) {});
  return frames;
}

// Before issue 14: a frozen revolution, CARLA's intensity, clear air.
const Frames& Town01TodayFrames() {
  static const Frames frames = RecordTown01([](sim::Scenario& sc) {
    sc.lidar.motion_distortion = false;
    sc.lidar.materials.enabled = false;
    sc.perception.pipeline.deskew = false;
    sc.perception.pipeline.weather_filter.enabled = false;
  });
  return frames;
}

// All the sensor's effects with fog V = 100 m and rain 25 mm/h.
const Frames& Town01WeatherFrames() {
  static const Frames frames = RecordTown01([](sim::Scenario& sc) {
    sc.lidar.weather.fog_visibility_m = 100.0;
    sc.lidar.weather.rain_mm_per_h = 25.0;
  });
  return frames;
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void RunPipeline(benchmark::State& state, const Frames& frames, int threads = 1) {
  Pipeline pipeline({}, threads);
  // One pass over the frames first, then the tracks forgotten (Reset keeps every buffer): the
  // measured frames are the loop's steady state, not the first-touch allocations of a new
  // pipeline (3-12 ms in its first frames, which decided the p99).
  for (size_t k = 0; k < frames.clouds.size(); ++k)
    pipeline.Process(frames.clouds[k], frames.speeds_mps[k], frames.yaw_rates_radps[k], kDt);
  pipeline.Reset();
  std::array<std::vector<double>, kStageCount> series;
  double detections = 0.0, confirmed = 0.0, roi = 0.0, voxels = 0.0, non_ground = 0.0,
         clusters = 0.0;
  size_t k = 0;
  for (auto _ : state) {
    const PerceptionFrame frame =
        pipeline.Process(frames.clouds[k], frames.speeds_mps[k], frames.yaw_rates_radps[k], kDt);
    benchmark::DoNotOptimize(frame.obstacles.data());
    for (int s = 0; s < kStageCount; ++s)
      series[static_cast<size_t>(s)].push_back(frame.times.ms[static_cast<size_t>(s)]);
    const PerceptionCounts& n = frame.counts;
    detections += n.detections;
    confirmed += n.confirmed_tracks;
    roi += n.roi_points;
    voxels += n.voxel_points;
    non_ground += n.non_ground_points;
    clusters += n.clusters;
    k = (k + 1) % frames.clouds.size();
  }
  const double frames_run = static_cast<double>(series[0].size());
  double total_mean = 0.0;
  for (const double ms : series[kStageTotal]) total_mean += ms / frames_run;
  for (int s = 0; s < kStageCount; ++s) {
    const auto& v = series[static_cast<size_t>(s)];
    double mean = 0.0;
    for (const double ms : v) mean += ms / frames_run;
    const std::string name(kPerceptionStageNames[static_cast<size_t>(s)]);
    state.counters[name + "_mean_ms"] = mean;
    state.counters[name + "_p99_ms"] = Percentile(v, 0.99);
    if (s != kStageTotal) state.counters[name + "_share_pct"] = 100.0 * mean / total_mean;
  }
  state.counters["points_in"] = frames.mean_points;
  state.counters["roi_points"] = roi / frames_run;
  state.counters["voxels"] = voxels / frames_run;
  state.counters["non_ground"] = non_ground / frames_run;
  state.counters["clusters"] = clusters / frames_run;
  state.counters["detections"] = detections / frames_run;
  state.counters["confirmed"] = confirmed / frames_run;
}
void BM_PerceptionPipelineTown(benchmark::State& state) { RunPipeline(state, TownFrames()); }
BENCHMARK(BM_PerceptionPipelineTown)->Iterations(kFrames)->Unit(benchmark::kMillisecond);

// Arg: the pipeline's threads (its stages' parallel loops; the output is the same).
void BM_PerceptionPipelineTown01Lidar(benchmark::State& state) {
  const Frames& frames = Town01LidarFrames();
  RunPipeline(state, frames, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_PerceptionPipelineTown01Lidar)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(200)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Issue 14's cost bar: the pipeline as it is now (de-skew, moving tracks' de-skew, the weather
// filter) on the default sensor's clouds (Arg 0: clear air) or with fog 100 m + rain 25 mm/h
// (Arg 1), against the pipeline before (no de-skew, no filter) on the idealised sensor's
// clouds. `vs_today`: the ratio of their per-frame times, frames interleaved (one thread).
void BM_PerceptionRealism(benchmark::State& state) {
  const Frames& today = Town01TodayFrames();
  const Frames& realism = state.range(0) == 0 ? Town01LidarFrames() : Town01WeatherFrames();
  PipelineConfig before;
  before.deskew = false;
  before.deskew_tracks.enabled = false;
  before.weather_filter.enabled = false;
  Pipeline pipeline_today(before, 1), pipeline_realism({}, 1);
  double today_ms = 0.0, realism_ms = 0.0;
  std::array<double, kStageCount> realism_stage_ms{};
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k % today.clouds.size(), j = k % realism.clouds.size();
    const PerceptionFrame a =
        pipeline_today.Process(today.clouds[i], today.speeds_mps[i], today.yaw_rates_radps[i], kDt);
    const PerceptionFrame b = pipeline_realism.Process(realism.clouds[j], realism.speeds_mps[j],
                                                       realism.yaw_rates_radps[j], kDt);
    benchmark::DoNotOptimize(a.obstacles.data());
    benchmark::DoNotOptimize(b.obstacles.data());
    today_ms += a.times.ms[kStageTotal];
    realism_ms += b.times.ms[kStageTotal];
    for (size_t s = 0; s < kStageTotal; ++s) realism_stage_ms[s] += b.times.ms[s];
    ++k;
  }
  state.counters["today_ms"] = today_ms / static_cast<double>(k);
  state.counters["realism_ms"] = realism_ms / static_cast<double>(k);
  state.counters["vs_today"] = realism_ms / today_ms;
  for (size_t s = 0; s < kStageTotal; ++s) {  // the realism pipeline's stages (ms)
    state.counters[std::string(kPerceptionStageNames[s])] =
        realism_stage_ms[s] / static_cast<double>(k);
  }
  state.counters["points_today"] = today.mean_points;
  state.counters["points_realism"] = realism.mean_points;
}
BENCHMARK(BM_PerceptionRealism)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(200)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One stage of the pipeline alone, on its inputs from the town01 clouds (each computed once,
// as the pipeline would, before timing): Arg 0 the voxel filter (on the region of interest),
// 1 ground fit and removal (on the voxels), 2 DBSCAN (on the non-ground points), 3 the region
// of interest (on the de-skewed cloud), 4 the ego's de-skew, 5 the weather filter (on the cloud
// as fired). One thread; for comparing a stage's implementations without the rest's noise.
void BM_PerceptionStageTown01(benchmark::State& state) {
  struct Inputs {
    std::vector<core::PointCloud> deskewed;
    std::vector<Points3f> roi, voxels, non_ground;
  };
  static const Inputs inputs = [] {
    const Frames& frames = Town01LidarFrames();
    const PipelineConfig config;
    Inputs in;
    VoxelWorkspace voxel_ws;
    GroundWorkspace ground_ws;
    for (size_t k = 0; k < frames.clouds.size(); ++k) {
      core::PointCloud deskewed;
      DeskewCloud(frames.clouds[k], frames.speeds_mps[k], frames.yaw_rates_radps[k], deskewed);
      Points3f roi, voxels, non_ground;
      CropRegionOfInterest(deskewed, config.roi, roi);
      VoxelDownsample(roi, config.voxel, voxel_ws, voxels);
      const GroundPlane plane = FitGroundPlane(voxels, config.ground, k, ground_ws);
      RemoveGround(voxels, plane, config.ground, non_ground);
      in.deskewed.push_back(std::move(deskewed));
      in.roi.push_back(std::move(roi));
      in.voxels.push_back(std::move(voxels));
      in.non_ground.push_back(std::move(non_ground));
    }
    return in;
  }();
  const Frames& frames = Town01LidarFrames();
  const PipelineConfig config;
  tbb::task_arena arena(1);
  VoxelWorkspace voxel_ws;
  GroundWorkspace ground_ws;
  DbscanWorkspace dbscan_ws;
  WeatherFilterWorkspace weather_ws;
  Clusters clusters;
  Points3f points;
  std::vector<Points3f> parts;
  core::PointCloud cloud;
  std::vector<int32_t> removed;
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % frames.clouds.size();
    arena.execute([&] {
      switch (state.range(0)) {
        case 0:
          VoxelDownsample(inputs.roi[i], config.voxel, voxel_ws, points);
          break;
        case 1: {
          const GroundPlane plane = FitGroundPlane(inputs.voxels[i], config.ground, i, ground_ws);
          RemoveGround(inputs.voxels[i], plane, config.ground, points, parts);
          break;
        }
        case 2:
          Dbscan(inputs.non_ground[i], config.dbscan, dbscan_ws, clusters);
          break;
        case 3:
          CropRegionOfInterest(inputs.deskewed[i], config.roi, points, parts);
          break;
        case 4:
          DeskewCloud(frames.clouds[i], frames.speeds_mps[i], frames.yaw_rates_radps[i], cloud);
          break;
        default:
          removed.clear();
          FilterWeather(frames.clouds[i], config.weather_filter, weather_ws, cloud, removed);
      }
    });
    benchmark::DoNotOptimize(points.data());
    benchmark::DoNotOptimize(cloud.data());
  }
}
BENCHMARK(BM_PerceptionStageTown01)
    ->DenseRange(0, 5)
    ->Iterations(1000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// Perception time against points in view (scripts/bench's curve): the town01 clouds thinned to
// Arg percent of their points (every point whose index mod 100 is below it: columns and rings
// thin evenly), one thread.
void BM_PerceptionVsPoints(benchmark::State& state) {
  static std::vector<Frames> thinned(101);
  const auto percent = static_cast<size_t>(state.range(0));
  Frames& frames = thinned[percent];
  if (frames.clouds.empty()) {
    const Frames& full = Town01LidarFrames();
    for (size_t k = 0; k < full.clouds.size(); ++k) {
      core::PointCloud cloud;
      for (size_t i = 0; i < full.clouds[k].size(); ++i)
        if (i % 100 < percent) cloud.push_back(full.clouds[k][i]);
      frames.Add(std::move(cloud), full.speeds_mps[k], full.yaw_rates_radps[k]);
    }
    frames.Finish();
  }
  RunPipeline(state, frames, 1);
}
BENCHMARK(BM_PerceptionVsPoints)
    ->Arg(25)
    ->Arg(50)
    ->Arg(75)
    ->Arg(100)
    ->Iterations(200)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace jointsim::perception

BENCHMARK_MAIN();

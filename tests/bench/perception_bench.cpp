// Perception pipeline time per frame on one thread: a default HDL-64E scan (64 x 1042 rays) of a
// street with 50 vehicles, buildings, fences, poles and trees, the ego driving at 6 m/s.
// Reports the mean and p99 of every stage over the frames as counters (ms), and the stage's
// share of the total.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "../perception/synthetic_scene.h"
#include "perception/pipeline.h"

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
  double mean_points = 0.0;
};

const Frames& TownFrames() {
  static const Frames frames = [] {
    Frames f;
    const test::Scene scene = test::MakeTownScene(1);
    for (int k = 0; k < kFrames; ++k) {
      const double t = k * kDt;
      const core::Pose2 T_world_ego{kEgoSpeed * t, -1.75, 0.0};
      f.clouds.push_back(
          test::ScanScene(scene, T_world_ego, t, BenchLidar(), static_cast<uint64_t>(k)));
      f.mean_points += static_cast<double>(f.clouds.back().size()) / kFrames;
    }
    return f;
  }();
  return frames;
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void BM_PerceptionPipelineTown(benchmark::State& state) {
  const Frames& frames = TownFrames();
  Pipeline pipeline;
  std::array<std::vector<double>, kStageCount> series;
  double detections = 0.0, confirmed = 0.0, voxels = 0.0, non_ground = 0.0, clusters = 0.0;
  size_t k = 0;
  for (auto _ : state) {
    const core::Obstacles obstacles = pipeline.Process(frames.clouds[k], kEgoSpeed, 0.0, kDt);
    benchmark::DoNotOptimize(obstacles.data());
    for (int s = 0; s < kStageCount; ++s)
      series[static_cast<size_t>(s)].push_back(pipeline.last_times().ms[static_cast<size_t>(s)]);
    const PerceptionCounts& n = pipeline.last_counts();
    detections += n.detections;
    confirmed += n.confirmed_tracks;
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
  state.counters["voxels"] = voxels / frames_run;
  state.counters["non_ground"] = non_ground / frames_run;
  state.counters["clusters"] = clusters / frames_run;
  state.counters["detections"] = detections / frames_run;
  state.counters["confirmed"] = confirmed / frames_run;
}
BENCHMARK(BM_PerceptionPipelineTown)->Iterations(kFrames)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace jointsim::perception

BENCHMARK_MAIN();

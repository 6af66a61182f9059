// The local planner on a recorded-like scene (tests/planning/planner_scene.h): a 200 m route of
// 2 m waypoints with a 90-degree turn, the ego at 10 m/s, 50 vehicles within 60 m. Targets on
// the development machine: path generation (steps 1-4) under 1 ms, speed planning (step 5)
// under 0.1 ms. The paper's Table I: 9-12 ms and 1-2 ms on average (Python/ROS).

#include <benchmark/benchmark.h>

#include "planning/local_planner.h"
#include "tests/planning/planner_scene.h"

namespace jointsim::planning {
namespace {

struct BenchInput {
  scene::BenchScene sc = scene::MakeBenchScene(1);
  PlannerInput input;
  BenchInput() {
    input.route_world = sc.route_world;
    input.T_world_ego = sc.T_world_ego;
    input.ego_speed_mps = sc.ego_speed_mps;
    input.speed_limit_mps = 15.0;
    input.obstacles_ego = sc.obstacles_ego;
    input.stop_distance_m = 80.0;  // a red light beyond the horizon: the stop case is evaluated
  }
};

void Counters(benchmark::State& state, const PathResult& path) {
  state.counters["path_points"] = static_cast<double>(path.path_ego.size());
  state.counters["free_points"] =
      static_cast<double>(path.collision.collision_free_path_ego.size());
  state.counters["obstacles_checked"] = static_cast<double>(path.collision.bounds.size());
}

void BM_PathGeneration(benchmark::State& state) {
  const BenchInput b;
  const PlannerConfig config;
  for (auto _ : state) {
    PathResult path = GeneratePath(b.input, config);
    benchmark::DoNotOptimize(path);
  }
  Counters(state, GeneratePath(b.input, config));
}
BENCHMARK(BM_PathGeneration)->Unit(benchmark::kMicrosecond);

void BM_SpeedPlanning(benchmark::State& state) {
  const BenchInput b;
  const PlannerConfig config;
  const PathResult path = GeneratePath(b.input, config);
  for (auto _ : state) {
    SpeedResult speed = PlanSpeed(path, b.input, config);
    benchmark::DoNotOptimize(speed);
  }
}
BENCHMARK(BM_SpeedPlanning)->Unit(benchmark::kMicrosecond);

void BM_LocalPlanner(benchmark::State& state) {
  const BenchInput b;
  const PlannerConfig config;
  for (auto _ : state) {
    PlannerResult result = PlanLocal(b.input, config);
    benchmark::DoNotOptimize(result);
  }
  Counters(state, GeneratePath(b.input, config));
}
BENCHMARK(BM_LocalPlanner)->Unit(benchmark::kMicrosecond);

// The bench scene without the vehicles that block the path (removed one by one, blocking
// first), so every path segment is scanned for every remaining bound: the collision check's
// worst case for this scene.
void BM_PathGenerationNoCut(benchmark::State& state) {
  BenchInput b;
  const PlannerConfig config;
  core::Obstacles kept = b.sc.obstacles_ego;
  for (;;) {
    b.input.obstacles_ego = kept;
    const PathResult path = GeneratePath(b.input, config);
    if (!path.collision.blocked()) break;
    kept.erase(kept.begin() + path.collision.blocking.index);
  }
  for (auto _ : state) {
    PathResult path = GeneratePath(b.input, config);
    benchmark::DoNotOptimize(path);
  }
  Counters(state, GeneratePath(b.input, config));
}
BENCHMARK(BM_PathGenerationNoCut)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace jointsim::planning

BENCHMARK_MAIN();

// The renderer in town01 with 50 vehicles and a full HDL-64E cloud (tests/lidar/lidar_scenes.h,
// as the lidar tests and benchmark build it), at 1280 x 720:
//  - one frame of each view: drawing, the 4x MSAA resolve, read-back and the text overlay
//    (and without MSAA, for its cost);
//  - encoding that frame as PNG (stb_image_write), and writing it (encode + atomic write);
//  - setting the renderer up (context, shaders, the town and vehicle meshes uploaded).
// llvmpipe draws on its own threads: wall-clock time, and the CPU time of the whole process
// (all of llvmpipe's threads), which does not depend on what else the machine runs.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "sim/lidar/lidar.h"
#include "sim/metrics/ego_evaluation.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_frame.h"
#include "tests/lidar/lidar_scenes.h"

namespace jointsim::sim {
namespace {

struct BenchScene {
  lidar_scenes::TrafficScene town = lidar_scenes::MakeTrafficScene("town01", 50, 1200);
  std::vector<LidarPoint> cloud;
  SceneFrame frame;

  BenchScene() {
    Lidar lidar(LidarConfig{}, 2);
    lidar.Scan(*town.scene, town.T_world_ego(), 0, 1, &cloud);
    // The world's frame of its last tick, with this cloud and its ground-truth obstacles drawn
    // as the perceived boxes too (a lidar run's red boxes cost the same).
    FillSceneFrame(*town.world, *town.last,
                   EgoEvaluator(EgoEvaluationContextOf(*town.world)).Evaluate(*town.last), &frame);
    frame.T_world_ego = town.T_world_ego();
    frame.cloud = cloud;
    frame.perceived = town.last->obstacles;
    frame.status.tracks = static_cast<int>(frame.perceived.size());
  }
};

BenchScene& Scene() {
  static BenchScene scene;
  return scene;
}

RenderConfig Config(int samples) {
  RenderConfig c;
  c.width_px = 1280;
  c.height_px = 720;
  c.samples = samples;
  return c;
}

void BM_RenderFrame(benchmark::State& state, RenderView view) {
  BenchScene& s = Scene();
  Renderer renderer(s.town.world->town(), LoadVehicleMeshes(VehicleModels()),
                    Config(static_cast<int>(state.range(0))));
  renderer.Draw(view, s.frame);  // llvmpipe compiles its shader variants on first use
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Draw(view, s.frame).rgba.data());
  state.counters["points"] = static_cast<double>(s.cloud.size());
  state.counters["vehicles"] = static_cast<double>(s.frame.vehicles.size());
  int visible = 0;  // drawn: the others are culled before the GPU sees them
  for (const FrameVehicle& v : s.frame.vehicles) {
    const Eigen::Vector3d centre(v.T_world_vehicle.x_m, v.T_world_vehicle.y_m, 1.0);
    visible += SphereMayBeVisible(renderer.CameraFor(view, s.frame.T_world_ego), centre, 4.0);
  }
  state.counters["drawn_vehicles"] = visible;
}
BENCHMARK_CAPTURE(BM_RenderFrame, bev, RenderView::kBev)
    ->Arg(4)
    ->Arg(1)
    ->ArgName("samples")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderFrame, chase, RenderView::kChase)
    ->Arg(4)
    ->Arg(1)
    ->ArgName("samples")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_EncodePng(benchmark::State& state, RenderView view) {
  BenchScene& s = Scene();
  Renderer renderer(s.town.world->town(), LoadVehicleMeshes(VehicleModels()), Config(4));
  const Image image = renderer.Draw(view, s.frame);
  std::string png;
  for (auto _ : state) EncodePng(image, &png);
  state.counters["kB"] = static_cast<double>(png.size()) / 1e3;
}
BENCHMARK_CAPTURE(BM_EncodePng, bev, RenderView::kBev)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EncodePng, chase, RenderView::kChase)->Unit(benchmark::kMillisecond);

// What the run loop does per view and selected tick: draw, read back, encode, write.
void BM_FrameToFile(benchmark::State& state, RenderView view) {
  BenchScene& s = Scene();
  Renderer renderer(s.town.world->town(), LoadVehicleMeshes(VehicleModels()), Config(4));
  const auto path = std::filesystem::temp_directory_path() /
                    ("jointsim_render_bench_" + std::to_string(getpid()) + ".png");
  std::string png;
  renderer.Draw(view, s.frame);
  for (auto _ : state) WritePng(path, renderer.Draw(view, s.frame), &png);
  std::filesystem::remove(path);
}
BENCHMARK_CAPTURE(BM_FrameToFile, bev, RenderView::kBev)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FrameToFile, chase, RenderView::kChase)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_RendererSetUp(benchmark::State& state) {
  BenchScene& s = Scene();
  const std::vector<VehicleMesh> meshes = LoadVehicleMeshes(VehicleModels());
  size_t triangles = 0;
  for (const TriangleMesh& m : s.town.world->town().meshes) triangles += m.triangles.size();
  for (auto _ : state) {
    Renderer renderer(s.town.world->town(), meshes, Config(4));
    benchmark::DoNotOptimize(&renderer);
  }
  state.counters["town_triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_RendererSetUp)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace jointsim::sim

BENCHMARK_MAIN();

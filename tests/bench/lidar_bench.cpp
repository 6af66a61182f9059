// The lidar in town01 with 50 vehicles (tests/lidar/lidar_scenes.h, as the tests build it):
//  - a full HDL-64E revolution (64 x 1042 = 66,688 rays) through the whole sensor — packets,
//    labels, noise, drop-off, records — on 1 and 2 threads;
//  - the same rays through a bare rtcIntersect16 loop over the same scene: the limit. The sensor
//    benchmark also reports `of_bare`, its rays/s as a fraction of the bare loop's, timed
//    interleaved in the same run in thread CPU time (target: >= 0.70 on one thread);
//  - the revolution with and without the spin (motion_distortion: per-column ego poses, 50
//    motion-blurred instances), `vs_off` the cost ratio timed interleaved in the same run;
//  - revolution time against rays: 32 x 1024, the HDL-64E's 64 x 1042, 128 x 2048, on 1 and 2
//    threads (scripts/bench's curve);
//  - weather (fog V = 100 m and rain 10 mm/h with their false returns) against clear air, and
//    the materials model against the idealised sensor: `cost_vs_clear` and
//    `cost_vs_ideal`, thread CPU time ratios of scans interleaved in the same run;
//  - all three effects (spin, materials, fog 100 m + rain 25 mm/h) against today's idealised
//    sensor: `vs_today` (issue 14's bar: <= 1.25);
//  - moving 50 instances and recommitting the top level, per tick;
//  - building the static town scene (target: < 1 s).

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <time.h>
#include <xmmintrin.h>

#include <cmath>
#include <utility>

#include "sim/lidar/lidar.h"
#include "sim/sensing/sensing.h"
#include "tests/lidar/lidar_scenes.h"

namespace jointsim::sim {
namespace {

lidar_scenes::TrafficScene& Town01() {
  static lidar_scenes::TrafficScene scene = lidar_scenes::MakeTrafficScene("town01", 50, 1200);
  return scene;
}

// The sensor's rays, with nothing done with the hits but counting them.
int64_t BareRevolution(const LidarScene& scene, const Lidar& lidar,
                       const core::Pose2& T_world_ego) {
  const LidarConfig& config = lidar.config();
  const BeamPattern& pattern = lidar.pattern();
  const int channels = static_cast<int>(pattern.elevations_rad.size());
  const auto ox = static_cast<float>(T_world_ego.x_m), oy = static_cast<float>(T_world_ego.y_m);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  int64_t hits = 0;
  for (int c = 0; c < config.columns; ++c) {
    const double az = pattern.azimuths_rad[static_cast<size_t>(c)] + T_world_ego.yaw_rad;
    const auto ca = static_cast<float>(std::cos(az)), sa = static_cast<float>(std::sin(az));
    for (int r0 = 0; r0 < channels; r0 += 16) {
      for (int i = 0; i < 16; ++i) {
        const double e =
            pattern.elevations_rad[static_cast<size_t>(std::min(r0 + i, channels - 1))];
        valid[i] = r0 + i < channels ? -1 : 0;
        packet.ray.org_x[i] = ox;
        packet.ray.org_y[i] = oy;
        packet.ray.org_z[i] = static_cast<float>(config.mount_z_m);
        packet.ray.dir_x[i] = static_cast<float>(std::cos(e)) * ca;
        packet.ray.dir_y[i] = static_cast<float>(std::cos(e)) * sa;
        packet.ray.dir_z[i] = static_cast<float>(std::sin(e));
        packet.ray.tnear[i] = static_cast<float>(config.min_range_m);
        packet.ray.tfar[i] = static_cast<float>(config.max_range_m);
        packet.ray.time[i] = 0.0f;
        packet.ray.mask[i] = 0xFFFFFFFFu;
        packet.ray.id[i] = 0;
        packet.ray.flags[i] = 0;
        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene.rtc_scene(), &context, &packet);
      for (int i = 0; i < 16; ++i)
        hits += valid[i] != 0 && packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    }
  }
  return hits;
}

// The benchmark's timed loop: one revolution per iteration from `at` (a pose or a sweep),
// rays per second reported; returns the last scan's stats (its cloud in *points).
template <typename At>
LidarScanStats TimeScans(benchmark::State& state, Lidar& lidar, const LidarScene& scene,
                         const At& at, std::vector<LidarPoint>* points) {
  LidarScanStats stats;
  int64_t tick = 0;
  for (auto _ : state) {
    stats = lidar.Scan(scene, at, tick++, 1, points);
    benchmark::DoNotOptimize(points->data());
  }
  state.SetItemsProcessed(state.iterations() * stats.rays);
  return stats;
}

// This thread's CPU time: the ratio to the bare loop should not depend on what else the machine
// is running.
double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void BM_LidarRevolution(benchmark::State& state) {
  auto& town = Town01();
  const int threads = static_cast<int>(state.range(0));
  LidarConfig config;
  config.motion_distortion = false;  // the idealised sensor, comparable with the bare loop
  Lidar lidar(config, threads);
  std::vector<LidarPoint> points;
  const LidarScanStats stats = TimeScans(state, lidar, *town.scene, town.T_world_ego(), &points);
  state.counters["rays"] = static_cast<double>(stats.rays);
  state.counters["points"] = static_cast<double>(stats.points);
  state.counters["vehicle_points"] = 0;
  for (const LidarPoint& p : points) state.counters["vehicle_points"] += p.actor_id > 0;
  if (threads == 1) {  // interleaved against the bare loop, so both see the same machine state
    double sensor_s = 0.0, bare_s = 0.0;
    const auto ftz = _mm_getcsr();
    for (int k = 0; k < 30; ++k) {
      const double t0 = ThreadSeconds();
      lidar.Scan(*town.scene, town.T_world_ego(), k, 1, &points);
      const double t1 = ThreadSeconds();
      _mm_setcsr(ftz | 0x8040);
      benchmark::DoNotOptimize(BareRevolution(*town.scene, lidar, town.T_world_ego()));
      _mm_setcsr(ftz);
      const double t2 = ThreadSeconds();
      sensor_s += t1 - t0;
      bare_s += t2 - t1;
    }
    state.counters["of_bare"] = bare_s / sensor_s;
  }
}
BENCHMARK(BM_LidarRevolution)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Every vehicle moving over the tick from its state a tick earlier (StateBefore: backed up
// along its velocity), as the closed loop places them.
void PlaceMoving(LidarScene& scene) {
  auto& town = Town01();
  const auto& actors = town.world->actors();
  const auto& vehicles = town.world->vehicles();
  for (size_t i = 1; i < actors.size(); ++i) {
    scene.SetVehicleMotion(actors[i].id, StateBefore(vehicles[i], 0.05).T_world_vehicle,
                           vehicles[i].T_world_vehicle, *actors[i].model);
  }
  scene.Commit();
}

// The same town with motion blur.
LidarScene& Town01Blurred() {
  static const std::unique_ptr<LidarScene> scene = [] {
    auto blurred = std::make_unique<LidarScene>(Town01().world->town(),
                                                LoadVehicleMeshes(VehicleModels()), true);
    PlaceMoving(*blurred);
    return blurred;
  }();
  return *scene;
}

// One revolution of `spinning` (the ego driving the last tick along its velocity over the
// motion-blurred town) when `on`, else of `frozen` (the whole revolution at the tick's end over
// the static town); with `on`, the cost ratio spinning / frozen, timed interleaved in the same
// run in thread CPU time, as the counter `ratio_name` (1 thread).
void TimeSpinningAgainstFrozen(benchmark::State& state, const LidarConfig& spinning,
                               const LidarConfig& frozen, bool on, const char* ratio_name) {
  auto& town = Town01();
  Lidar lidar_on(spinning, 1), lidar_off(frozen, 1);
  const core::Pose2 T_end = town.T_world_ego();
  const EgoSweep sweep{StateBefore(town.world->vehicles()[0], 0.05).T_world_vehicle, T_end, 0.05};
  const LidarScene& blurred = Town01Blurred();
  std::vector<LidarPoint> points;
  LidarScanStats stats;
  int64_t tick = 0;
  for (auto _ : state) {
    stats = on ? lidar_on.Scan(blurred, sweep, tick++, 1, &points)
               : lidar_off.Scan(*town.scene, T_end, tick++, 1, &points);
    benchmark::DoNotOptimize(points.data());
  }
  state.SetItemsProcessed(state.iterations() * stats.rays);
  state.counters["points"] = static_cast<double>(stats.points);
  state.counters["weather_points"] = static_cast<double>(stats.weather);
  if (!on) return;
  double on_s = 0.0, off_s = 0.0;
  for (int k = 0; k < 30; ++k) {
    const double t0 = ThreadSeconds();
    lidar_on.Scan(blurred, sweep, k, 1, &points);
    const double t1 = ThreadSeconds();
    lidar_off.Scan(*town.scene, T_end, k, 1, &points);
    const double t2 = ThreadSeconds();
    on_s += t1 - t0;
    off_s += t2 - t1;
  }
  state.counters[ratio_name] = on_s / off_s;
}

// One revolution with the spin (Arg 1: motion_distortion, instances moving) or without it
// (Arg 0: today's sensor); `vs_off`, the on/off time ratio.
void BM_LidarRevolutionMotion(benchmark::State& state) {
  LidarConfig config_on, config_off;
  config_off.motion_distortion = false;
  TimeSpinningAgainstFrozen(state, config_on, config_off, state.range(0) != 0, "vs_off");
}
BENCHMARK(BM_LidarRevolutionMotion)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Revolution time against rays (scripts/bench's curve): Args {channels, columns, threads}; 64 x
// 1042 is the HDL-64E's own pattern, the others uniform from +2 to -24.9 deg (a 32 x 1024 and a
// 128 x 2048 sensor), all with the spin (motion_distortion) as a run has it.
void BM_LidarPattern(benchmark::State& state) {
  auto& town = Town01();
  LidarConfig config;
  config.channels = static_cast<int>(state.range(0));
  config.columns = static_cast<int>(state.range(1));
  config.pattern = config.channels == 64 && config.columns == 1042 ? BeamPatternKind::kHdl64e
                                                                   : BeamPatternKind::kUniform;
  config.allow_expensive = true;
  Lidar lidar(config, static_cast<int>(state.range(2)));
  std::vector<LidarPoint> points;
  LidarScanStats stats;
  int64_t tick = 0;
  const EgoSweep sweep{StateBefore(town.world->vehicles()[0], 0.05).T_world_vehicle,
                       town.T_world_ego(), 0.05};
  const LidarScene& scene = Town01Blurred();     // built before the clock starts
  lidar.Scan(scene, sweep, tick++, 1, &points);  // and the record buffer sized
  for (auto _ : state) {
    stats = lidar.Scan(scene, sweep, tick++, 1, &points);
    benchmark::DoNotOptimize(points.data());
  }
  state.SetItemsProcessed(state.iterations() * stats.rays);
  state.counters["rays"] = static_cast<double>(stats.rays);
  state.counters["points"] = static_cast<double>(stats.points);
}
BENCHMARK(BM_LidarPattern)
    ->Args({32, 1024, 1})
    ->Args({64, 1042, 1})
    ->Args({128, 2048, 1})
    ->Args({32, 1024, 2})
    ->Args({64, 1042, 2})
    ->Args({128, 2048, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Thread CPU seconds of `scans` revolutions of each config, interleaved.
std::pair<double, double> InterleavedSeconds(const LidarConfig& a, const LidarConfig& b,
                                             int scans) {
  auto& town = Town01();
  Lidar lidar_a(a, 1), lidar_b(b, 1);
  std::vector<LidarPoint> points;
  double a_s = 0.0, b_s = 0.0;
  for (int k = 0; k < scans; ++k) {
    const double t0 = ThreadSeconds();
    lidar_a.Scan(*town.scene, town.T_world_ego(), k, 1, &points);
    const double t1 = ThreadSeconds();
    lidar_b.Scan(*town.scene, town.T_world_ego(), k, 1, &points);
    const double t2 = ThreadSeconds();
    a_s += t1 - t0;
    b_s += t2 - t1;
  }
  return {a_s, b_s};
}

// Arg 0: clear air (the default materials model); 1: fog 100 m + rain 10 mm/h.
void BM_LidarWeather(benchmark::State& state) {
  auto& town = Town01();
  LidarConfig clear;
  LidarConfig weather;
  weather.weather.fog_visibility_m = 100.0;
  weather.weather.rain_mm_per_h = 10.0;
  const LidarConfig& config = state.range(0) == 0 ? clear : weather;
  Lidar lidar(config, 1);
  std::vector<LidarPoint> points;
  const LidarScanStats stats = TimeScans(state, lidar, *town.scene, town.T_world_ego(), &points);
  state.counters["points"] = static_cast<double>(stats.points);
  state.counters["weather_points"] = static_cast<double>(stats.weather);
  if (state.range(0) == 1) {
    const auto [clear_s, weather_s] = InterleavedSeconds(clear, weather, 20);
    state.counters["cost_vs_clear"] = weather_s / clear_s;
  } else {
    LidarConfig ideal;
    ideal.materials.enabled = false;
    const auto [ideal_s, clear_s] = InterleavedSeconds(ideal, clear, 20);
    state.counters["cost_vs_ideal"] = clear_s / ideal_s;
  }
}
BENCHMARK(BM_LidarWeather)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Issue 14's cost bar: one revolution with all three effects (the spin over a motion-blurred
// scene, materials, fog V = 100 m with rain 25 mm/h and their false returns; Arg 1), or the
// spin and materials in clear air (the defaults; Arg 2), against today's idealised sensor (a
// frozen revolution, CARLA's intensity, clear air; Arg 0). `vs_today`: their time ratio.
void BM_LidarRealism(benchmark::State& state) {
  LidarConfig today, realism;
  today.motion_distortion = false;
  today.materials.enabled = false;
  if (state.range(0) == 1) {
    realism.weather.fog_visibility_m = 100.0;
    realism.weather.rain_mm_per_h = 25.0;
  }
  TimeSpinningAgainstFrozen(state, realism, today, state.range(0) != 0, "vs_today");
}
BENCHMARK(BM_LidarRealism)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BareIntersect16Revolution(benchmark::State& state) {
  auto& town = Town01();
  const Lidar lidar(LidarConfig{}, 1);
  const auto csr = _mm_getcsr();
  _mm_setcsr(csr | 0x8040);
  int64_t hits = 0;
  for (auto _ : state) {
    hits = BareRevolution(*town.scene, lidar, town.T_world_ego());
    benchmark::DoNotOptimize(hits);
  }
  _mm_setcsr(csr);
  state.SetItemsProcessed(state.iterations() * 64 * lidar.config().columns);
  state.counters["hits"] = static_cast<double>(hits);
}
BENCHMARK(BM_BareIntersect16Revolution)->Unit(benchmark::kMillisecond)->UseRealTime();

// Arg 0: the static scene (one pose per instance); Arg 1: the motion-blurred one (two time
// steps per instance, Embree's motion-blur BVH over them).
void BM_MoveInstancesAndCommit(benchmark::State& state) {
  auto& town = Town01();
  const bool blurred = state.range(0) != 0;
  LidarScene& scene = blurred ? Town01Blurred() : *town.scene;
  const auto& actors = town.world->actors();
  const auto& vehicles = town.world->vehicles();
  int k = 0;
  for (auto _ : state) {
    const double dx = (k++ & 1) ? 0.05 : -0.05;  // every instance moves every tick
    for (size_t i = 1; i < actors.size(); ++i) {
      core::Pose2 T = vehicles[i].T_world_vehicle;
      T.x_m += dx;
      core::Pose2 T_before = T;
      T_before.x_m -= 0.5;
      scene.SetVehicleMotion(actors[i].id, T_before, T, *actors[i].model);
    }
    scene.Commit();
  }
  if (blurred)
    PlaceMoving(scene);
  else
    town.PlaceVehicles();
  state.counters["instances"] = static_cast<double>(scene.vehicle_count());
}
BENCHMARK(BM_MoveInstancesAndCommit)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_BuildStaticScene(benchmark::State& state) {
  auto& town = Town01();
  const std::vector<VehicleMesh> meshes = LoadVehicleMeshes(VehicleModels());
  size_t triangles = 0;
  for (auto _ : state) {
    LidarScene scene(town.world->town(), meshes);
    triangles = scene.static_triangle_count();
  }
  state.counters["static_triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_BuildStaticScene)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace jointsim::sim

BENCHMARK_MAIN();

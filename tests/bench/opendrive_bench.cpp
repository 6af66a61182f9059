// Parse + build of CARLA's Town01 from its OpenDRIVE file (issue 13 asks <= 1 s): the XML,
// sampling, lane graph, lights, meshes and decorations, i.e. BuildTown as a run does it.
//   build/tests/bench/opendrive_bench

#include <benchmark/benchmark.h>

#include "sim/town/town.h"

namespace {

void BM_BuildTown01FromOpenDrive(benchmark::State& state) {
  jointsim::sim::TownConfig config;
  config.opendrive = "assets/maps/Town01.xodr";
  for (auto _ : state) {
    jointsim::sim::Town town = jointsim::sim::BuildTown(config);
    benchmark::DoNotOptimize(town.lanes.data());
  }
}
BENCHMARK(BM_BuildTown01FromOpenDrive)->Unit(benchmark::kMillisecond);

void BM_BuildProceduralTown01(benchmark::State& state) {
  for (auto _ : state) {
    jointsim::sim::Town town = jointsim::sim::BuildTown(jointsim::sim::TownPreset("town01"));
    benchmark::DoNotOptimize(town.lanes.data());
  }
}
BENCHMARK(BM_BuildProceduralTown01)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

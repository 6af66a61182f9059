// The weather filter (perception/weather_filter.h) against the labelled clouds of the lidar's
// weather model in town01: its point-level precision and recall on weather returns, and what
// it takes from vehicles.

#include <gtest/gtest.h>

#include "perception/weather_filter.h"
#include "sim/lidar/lidar.h"
#include "sim/sensing/sensing.h"
#include "tests/lidar/lidar_scenes.h"

namespace jointsim::sim {
namespace {

struct FilterScore {
  int64_t weather = 0, removed = 0, removed_weather = 0, vehicle = 0, removed_vehicle = 0;
  double precision() const { return double(removed_weather) / double(removed); }
  double recall() const { return double(removed_weather) / double(weather); }
};

FilterScore ScoreFilter(double fog_visibility_m, double rain_mm_per_h,
                        perception::WeatherFilterConfig filter = {}) {
  auto traffic = lidar_scenes::MakeTrafficScene("town01", 50, 200);
  LidarConfig config;
  config.weather.fog_visibility_m = fog_visibility_m;
  config.weather.rain_mm_per_h = rain_mm_per_h;
  Lidar lidar(config, 1);
  filter.azimuth_step_rad = 2.0 * 3.14159265358979 / config.columns;
  FilterScore score;
  std::vector<LidarPoint> cloud;
  core::PointCloud cloud_ego, out;
  perception::WeatherFilterWorkspace ws;
  std::vector<int32_t> removed;
  for (int actor = 1; actor <= 8; ++actor) {  // eight views, a vehicle 8 m ahead in each
    lidar.Scan(*traffic.scene, traffic.BehindActor(actor, 8.0), actor, 1, &cloud);
    ToPerceptionCloud(cloud, 0.0, cloud_ego);
    perception::FilterWeather(cloud_ego, filter, ws, out, removed);
    for (const LidarPoint& p : cloud) {
      score.weather += p.semantic == SemanticClass::kWeather;
      score.vehicle += p.semantic == SemanticClass::kVehicle;
    }
    for (const int32_t i : removed) {
      const SemanticClass s = cloud[static_cast<size_t>(i)].semantic;
      ++score.removed;
      score.removed_weather += s == SemanticClass::kWeather;
      score.removed_vehicle += s == SemanticClass::kVehicle;
    }
  }
  return score;
}

// The default filter (DROR, the intensity gate and the bright-neighbour rule within 7 m):
// in fog V = 100 m it leaves 0.3 % of the echoes (DROR alone: 5 %, whose clumps became
// tracks) at a cost of 2.2 % of the points of the vehicles 8 m ahead (their dim faces among
// dim neighbours; DROR alone 0.8 %). Measured: precision 0.994, recall 0.9974, 445 of 20,685.
TEST(WeatherPerception, FilterPrecisionAndRecallInFog) {
  const FilterScore s = ScoreFilter(100.0, 0.0);
  ASSERT_GT(s.weather, 50000);  // ~19,000 a scan at V = 100 m
  EXPECT_GT(s.precision(), 0.98) << s.removed_weather << " / " << s.removed;
  EXPECT_GT(s.recall(), 0.99) << s.removed_weather << " / " << s.weather;
  EXPECT_LT(double(s.removed_vehicle), 0.03 * double(s.vehicle));
}

// In 25 mm/h rain every drop echo goes, and so do real dim points within 7 m (rain's
// extinction dims asphalt to 0-1 there: point precision 0.47) and 4 % of the vehicles' points
// (a black car 6-8 m away in heavy rain is dim all over). Measured: precision 0.474, recall
// 1.0000, 822 of 20,521 vehicle points. DROR alone: 0.910, 0.9794, 198.
TEST(WeatherPerception, FilterPrecisionAndRecallInRain) {
  const FilterScore s = ScoreFilter(0.0, 25.0);
  ASSERT_GT(s.weather, 1000);
  EXPECT_GT(s.precision(), 0.4) << s.removed_weather << " / " << s.removed;
  EXPECT_GT(s.recall(), 0.999) << s.removed_weather << " / " << s.weather;
  EXPECT_LT(double(s.removed_vehicle), 0.05 * double(s.vehicle));
}

// DROR and the intensity gate alone, out to 15 m (the filter before the bright-neighbour rule):
// fewer real points go, 20 times more fog echoes stay.
TEST(WeatherPerception, DrorAloneKeepsMoreOfBoth) {
  perception::WeatherFilterConfig dror;
  dror.require_bright_neighbour = false;
  dror.max_range_m = 15.0;
  const FilterScore s = ScoreFilter(100.0, 0.0, dror);
  const FilterScore d = ScoreFilter(100.0, 0.0);
  EXPECT_GT(s.precision(), 0.93);
  EXPECT_LT(s.recall(), 0.96);
  EXPECT_LT(double(s.removed_vehicle), 0.01 * double(s.vehicle));
  EXPECT_GT(double(s.weather - s.removed_weather), 10.0 * double(d.weather - d.removed_weather));
}

}  // namespace
}  // namespace jointsim::sim

// The weather filter (perception/weather_filter.h) on hand-made clouds: isolated dim points
// near the sensor go, dense or bright or far ones stay, and the radius grows with range.

#include "perception/weather_filter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace jointsim::perception {
namespace {

constexpr float kDim = 0.0f;            // the 8-bit value 0
constexpr float kBright = 20.0f / 255;  // a 20 % surface

// A vertical patch of points 2 cm apart (denser than any search radius below 10 m).
void AddPatch(float x, float y, float intensity, core::PointCloud* cloud) {
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j)
      cloud->push_back({x, y + 0.02f * float(i), 1.0f + 0.02f * float(j), intensity});
  }
}

// DROR and the intensity gate alone (the bright-neighbour rule off), out to 15 m.
WeatherFilterConfig DrorOnly() {
  WeatherFilterConfig config;
  config.require_bright_neighbour = false;
  config.max_range_m = 15.0;
  return config;
}

TEST(WeatherFilter, RemovesOnlyNearDimIsolatedPoints) {
  core::PointCloud cloud;
  cloud.push_back({3.0f, 0.0f, 1.5f, kDim});     // 0: isolated, dim, near: removed
  cloud.push_back({0.0f, -4.0f, 2.0f, kDim});    // 1: the same: removed
  cloud.push_back({3.0f, 2.0f, 1.5f, kBright});  // 2: isolated but bright: kept
  cloud.push_back({20.0f, 0.0f, 1.5f, kDim});    // 3: isolated, dim, beyond 15 m: kept
  AddPatch(6.0f, 1.0f, kDim, &cloud);            // 4..28: dim but dense (a black car): kept
  const WeatherFilterConfig config = DrorOnly();
  WeatherFilterWorkspace ws;
  core::PointCloud out;
  std::vector<int32_t> removed;
  ASSERT_EQ(FilterWeather(cloud, config, ws, out, removed), 2u);
  EXPECT_EQ(removed, (std::vector<int32_t>{0, 1}));
  ASSERT_EQ(out.size(), cloud.size() - 2);
  EXPECT_EQ(out[0].x_m, 3.0f);  // input order kept
  EXPECT_EQ(out[0].y_m, 2.0f);
}

TEST(WeatherFilter, RadiusGrowsWithRange) {
  // A row of four dim points 0.15 m apart, with k_min = 1. At 4 m the radius is
  // max(0.04, 3 x 4 x 0.00603) = 0.072 m < 0.15 m: every point is isolated. At 12 m it is
  // 3 x 12 x 0.00603 = 0.217 m > 0.15 m: every point has a neighbour.
  WeatherFilterConfig config = DrorOnly();
  config.min_neighbours = 1;
  for (const float range : {4.0f, 12.0f}) {
    core::PointCloud cloud;
    for (int k = 0; k < 4; ++k) cloud.push_back({range, 0.15f * float(k), 1.0f, kDim});
    WeatherFilterWorkspace ws;
    core::PointCloud out;
    std::vector<int32_t> removed;
    FilterWeather(cloud, config, ws, out, removed);
    EXPECT_EQ(removed.size(), range < 10.0f ? 4u : 0u) << range;
  }
}

TEST(WeatherFilter, BrightNeighbourRuleRemovesDenseDimClumps) {
  // A dense clump of dim points (fog echoes that happen to neighbour each other) survives
  // DROR; with require_bright_neighbour (the default) it goes, unless a bright point lies
  // within the radius; beyond max_range_m (7 m) nothing is tested.
  core::PointCloud cloud;
  AddPatch(4.0f, 0.0f, kDim, &cloud);              // 0..24: dim only
  AddPatch(4.0f, 2.0f, kDim, &cloud);              // 25..49: dim ...
  cloud.push_back({4.0f, 2.04f, 1.02f, kBright});  // 50: ... with a bright point among them
  AddPatch(8.0f, 0.0f, kDim, &cloud);              // 51..75: dim only, beyond 7 m: kept
  WeatherFilterConfig config = DrorOnly();
  config.max_range_m = WeatherFilterConfig{}.max_range_m;
  EXPECT_TRUE(WeatherFilterConfig{}.require_bright_neighbour);
  WeatherFilterWorkspace ws;
  core::PointCloud out;
  std::vector<int32_t> removed;
  EXPECT_EQ(FilterWeather(cloud, config, ws, out, removed), 0u);
  config.require_bright_neighbour = true;
  // The second patch's points within 0.072 m (the radius at 4 m) of the bright point stay.
  const size_t n = FilterWeather(cloud, config, ws, out, removed);
  EXPECT_GE(n, 25u);
  EXPECT_LT(n, 50u);
  for (size_t k = 0; k < 25; ++k) EXPECT_EQ(removed[k], static_cast<int32_t>(k));
}

TEST(WeatherFilter, DisabledOrClearCopiesNothing) {
  core::PointCloud cloud;
  AddPatch(5.0f, 0.0f, kBright, &cloud);
  WeatherFilterWorkspace ws;
  core::PointCloud out;
  std::vector<int32_t> removed;
  EXPECT_EQ(FilterWeather(cloud, WeatherFilterConfig{}, ws, out, removed), 0u);
  EXPECT_TRUE(out.empty());
  cloud.push_back({3.0f, 0.0f, 1.5f, kDim});
  WeatherFilterConfig off;
  off.enabled = false;
  EXPECT_EQ(FilterWeather(cloud, off, ws, out, removed), 0u);
  EXPECT_EQ(FilterWeather(cloud, WeatherFilterConfig{}, ws, out, removed), 1u);
}

// The filter's answer is the definition's, whatever cells the grid puts points in: on a cloud
// of dim and bright points spread so that their spacing is about the search radius (at 2, 4
// and 6.5-7.5 m, across the near region's edge) and of clumps, every removed index is the one
// an all-pairs search gives (neighbours among the near points, as the filter searches), with
// and without the bright-neighbour rule, the sensor off the ego's origin. A grid whose cells
// were smaller than the radius fails it.
TEST(WeatherFilter, RemovesWhatAnAllPairsSearchRemoves) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  core::PointCloud cloud;
  const Eigen::Vector2d sensor(1.2, -0.3);
  const auto intensity = [&] { return unit(rng) < 0.2f ? kBright : kDim; };
  // {range of the box's near face, its depth and width, height, points}
  for (const auto& [range, side, height, points] : std::vector<std::array<float, 4>>{
           {2.0f, 0.5f, 0.2f, 800}, {4.0f, 1.0f, 0.4f, 1100}, {6.5f, 1.0f, 0.4f, 400}}) {
    for (int k = 0; k < static_cast<int>(points); ++k) {
      cloud.push_back({float(sensor.x()) + range + side * unit(rng),
                       float(sensor.y()) + side * (unit(rng) - 0.5f), height * unit(rng),
                       intensity()});
    }
  }
  for (int clump = 0; clump < 60; ++clump) {
    const float range = 1.0f + 7.5f * unit(rng), azimuth = 6.2832f * unit(rng);
    const float x = float(sensor.x()) + range * std::cos(azimuth);
    const float y = float(sensor.y()) + range * std::sin(azimuth);
    const float z = -1.5f + 3.0f * unit(rng), spread = 0.02f + 0.2f * unit(rng);
    const int points = 1 + static_cast<int>(12 * unit(rng));
    for (int k = 0; k < points; ++k) {
      cloud.push_back({x + spread * (unit(rng) - 0.5f), y + spread * (unit(rng) - 0.5f),
                       z + spread * (unit(rng) - 0.5f), intensity()});
    }
  }
  for (const bool bright_rule : {false, true}) {
    WeatherFilterConfig config;
    config.require_bright_neighbour = bright_rule;
    config.sensor_xy_ego = sensor;
    const auto range = [&](const core::CloudPoint& p) {
      return std::sqrt((p.x_m - sensor.x()) * (p.x_m - sensor.x()) +
                       (p.y_m - sensor.y()) * (p.y_m - sensor.y()));
    };
    std::vector<int32_t> expected;
    for (size_t i = 0; i < cloud.size(); ++i) {
      const core::CloudPoint& p = cloud[i];
      if (range(p) >= config.max_range_m || p.intensity >= config.max_intensity) continue;
      const double r = std::max(config.min_radius_m,
                                config.radius_multiplier * range(p) * config.azimuth_step_rad);
      int neighbours = 0;
      bool bright = !bright_rule;
      for (size_t j = 0; j < cloud.size(); ++j) {
        const core::CloudPoint& q = cloud[j];
        const double dx = q.x_m - p.x_m, dy = q.y_m - p.y_m, dz = q.z_m - p.z_m;
        if (j == i || range(q) >= config.max_range_m || dx * dx + dy * dy + dz * dz > r * r)
          continue;
        ++neighbours;
        bright = bright || q.intensity >= config.max_intensity;
      }
      if (neighbours < config.min_neighbours || !bright) expected.push_back(int32_t(i));
    }
    WeatherFilterWorkspace ws;
    core::PointCloud out;
    std::vector<int32_t> removed;
    FilterWeather(cloud, config, ws, out, removed);
    ASSERT_GT(expected.size(), 20u) << bright_rule;
    ASSERT_LT(expected.size(), cloud.size() / 2) << bright_rule;
    EXPECT_EQ(removed, expected) << bright_rule;
  }
}

}  // namespace
}  // namespace jointsim::perception

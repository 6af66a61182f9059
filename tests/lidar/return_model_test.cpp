// The return model (sim/lidar/return_model.h) against closed forms: Koschmieder's and Goodin's
// extinctions, two-way attenuation, the detection range in fog matched by casts against a
// wall, black and white cars vanishing, false-return rates against the model's expectation,
// range noise growing with the attenuation, and determinism.

#include "sim/lidar/return_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "sim/lidar/float_math.h"
#include "sim/lidar/lidar.h"
#include "tests/lidar/lidar_scenes.h"

namespace jointsim::sim {
namespace {

using lidar_scenes::Box;
using lidar_scenes::OneRing;
using lidar_scenes::TownOf;

constexpr double kTol = 1e-12;

// A building wall facing -x at x = distance (the sensor sits at the origin, 1.9 m up).
Town WallAt(double distance_m) {
  const auto d = static_cast<float>(distance_m);
  return TownOf({Box({d, -200.0f, 0.0f}, {d + 1.0f, 200.0f, 30.0f}, SemanticClass::kBuilding)});
}

std::vector<LidarPoint> Scan(const LidarScene& scene, const LidarConfig& config,
                             const core::Pose2& pose = {}, int threads = 1, uint64_t seed = 1,
                             LidarScanStats* stats = nullptr) {
  Lidar lidar(config, threads);
  std::vector<LidarPoint> points;
  const LidarScanStats s = lidar.Scan(scene, pose, 3, seed, &points);
  if (stats) *stats = s;
  return points;
}

bool Column0Returns(const std::vector<LidarPoint>& points) {
  for (const LidarPoint& p : points) {
    if (p.azimuth_rad == 0.0f && p.semantic == SemanticClass::kBuilding) return true;
  }
  return false;
}

TEST(ReturnModel, KoschmiederAndGoodinExtinction) {
  EXPECT_NEAR(FogExtinctionPerM(1000.0), 3.912e-3, kTol);
  EXPECT_NEAR(FogExtinctionPerM(50.0), 0.07824, kTol);
  EXPECT_EQ(FogExtinctionPerM(0.0), 0.0);  // no fog
  // 0.01 R^0.6: 10^0.6 = 3.98107170553497.
  EXPECT_NEAR(RainExtinctionPerM(10.0), 0.0398107170553497, kTol);
  EXPECT_NEAR(RainExtinctionPerM(1.0), 0.01, kTol);
  EXPECT_EQ(RainExtinctionPerM(0.0), 0.0);
  EXPECT_NEAR(RainExtinctionPerM(10.0, 0.002), 0.2 * 0.0398107170553497, kTol);
  WeatherConfig both;
  both.fog_visibility_m = 1000.0;
  both.rain_mm_per_h = 1.0;
  EXPECT_NEAR(WeatherExtinctionPerM(both), 0.013912, kTol);
}

TEST(ReturnModel, TwoWayAttenuation) {
  // At half the visibility the light has crossed V out and back: Koschmieder's 2 % contrast.
  const double alpha = FogExtinctionPerM(100.0);
  EXPECT_NEAR(TwoWayTransmission(alpha, 50.0), 0.02, 1e-4);  // exp(-3.912) = 0.020003
  EXPECT_NEAR(TwoWayTransmission(alpha, 50.0), std::exp(-3.912), kTol);
  EXPECT_NEAR(ReceivedPower(0.5, 0.8, 20.0, alpha), 0.5 * 0.8 / 400.0 * std::exp(-1.5648), kTol);
}

TEST(ReturnModel, DetectionThresholdFromTheDataSheet) {
  const MaterialsConfig m;
  EXPECT_NEAR(DetectionThreshold(m), 0.10 / 2500.0, kTol);
  // Clear air: a 10 % target is lost beyond 50 m, an 80 % one beyond sqrt(8) x 50 = 141 m.
  EXPECT_NEAR(MaxDetectableRange(0.10, 1.0, 0.0, DetectionThreshold(m)), 50.0, 1e-9);
  EXPECT_NEAR(MaxDetectableRange(0.80, 1.0, 0.0, DetectionThreshold(m)), 141.4213562, 1e-6);
}

TEST(ReturnModel, MaxRangeInFogSolvesTheThreshold) {
  const double p_min = DetectionThreshold(MaterialsConfig{});
  for (const double v : {30.0, 100.0, 300.0, 1000.0}) {
    const double alpha = FogExtinctionPerM(v);
    const double r = MaxDetectableRange(0.35, 1.0, alpha, p_min);
    EXPECT_NEAR(ReceivedPower(0.35, 1.0, r, alpha) / p_min, 1.0, 1e-9) << "V = " << v;
    EXPECT_LT(r, MaxDetectableRange(0.35, 1.0, 0.0, p_min));
  }
  // V = 100 m, a facade (0.35): r e^(alpha r) = sqrt(0.35 / 4e-5) = 93.54 gives r = 29.50 m
  // (29.50 e^(0.03912 x 29.50) = 29.50 x 3.1708 = 93.54).
  EXPECT_NEAR(MaxDetectableRange(0.35, 1.0, FogExtinctionPerM(100.0), p_min), 29.50, 0.01);
}

TEST(ReturnModel, WallVanishesAtTheClosedFormRangeInFog) {
  LidarConfig config = OneRing();
  config.weather.fog_visibility_m = 100.0;
  config.weather.false_returns = false;  // the surface alone
  const double p_min = DetectionThreshold(config.materials);
  const double r_max = MaxDetectableRange(StaticReflectivity({}, SemanticClass::kBuilding), 1.0,
                                          FogExtinctionPerM(100.0), p_min);
  EXPECT_TRUE(Column0Returns(Scan(LidarScene(WallAt(r_max - 0.05), {}), config)));
  EXPECT_FALSE(Column0Returns(Scan(LidarScene(WallAt(r_max + 0.05), {}), config)));
  // Clear air: the same wall is seen far beyond.
  config.weather.fog_visibility_m = 0.0;
  EXPECT_TRUE(Column0Returns(Scan(LidarScene(WallAt(r_max + 20.0), {}), config)));
}

TEST(ReturnModel, IntensityIsRangeCompensatedReflectivityInEightBits) {
  const LidarConfig config = OneRing();
  const auto points = Scan(LidarScene(WallAt(10.0), {}), config);
  ASSERT_TRUE(Column0Returns(points));
  for (const LidarPoint& p : points) {
    if (p.azimuth_rad != 0.0f) continue;
    EXPECT_FLOAT_EQ(p.intensity, 35.0f / 255.0f);  // 100 x 0.35 x cos 0
  }
}

int VehiclePoints(const LidarConfig& config, PaintColour paint, double distance_m) {
  LidarScene scene(TownOf({}), LoadVehicleMeshes(VehicleModels()));
  scene.SetVehiclePose(1, {distance_m, 0.0, 0.0}, *FindVehicleModel("sedan"));  // rear to us
  scene.SetVehiclePaint(1, paint);
  scene.Commit();
  int n = 0;
  for (const LidarPoint& p : Scan(scene, config)) n += p.actor_id == 1;
  return n;
}

TEST(ReturnModel, BlackCarVanishesBeforeAWhiteOne) {
  LidarConfig config;
  config.range_stddev_m = 0.0;
  const double p_min = DetectionThreshold(config.materials);
  // Black paint is lost wherever rho cos / r^2 < P_min, at every incidence beyond
  // sqrt(0.05 / 4e-5) = 35.4 m; what is left of a black car there is its glass, lights and
  // plate. White paint holds out to 137 m at normal incidence.
  const double black_paint_limit = MaxDetectableRange(0.05, 1.0, 0.0, p_min);
  EXPECT_NEAR(black_paint_limit, 35.36, 0.01);
  const int black_near = VehiclePoints(config, PaintColour::kBlack, 15.0);
  const int white_near = VehiclePoints(config, PaintColour::kWhite, 15.0);
  EXPECT_GT(black_near, 100);
  EXPECT_LT(black_near, white_near);
  const int black_far = VehiclePoints(config, PaintColour::kBlack, 60.0);
  const int white_far = VehiclePoints(config, PaintColour::kWhite, 60.0);
  EXPECT_GE(white_far, 10);
  EXPECT_LE(black_far, white_far / 2);
  // Fog takes both, the black car first: at V = 60 m neither paint survives 60 m
  // (white: r e^(alpha r) = 136.9 gives 25.67 m: 25.67 x e^(0.0652 x 25.67) = 136.9).
  config.weather.fog_visibility_m = 60.0;
  config.weather.false_returns = false;
  EXPECT_NEAR(MaxDetectableRange(0.75, 1.0, FogExtinctionPerM(60.0), p_min), 25.67, 0.01);
  EXPECT_GT(VehiclePoints(config, PaintColour::kWhite, 20.0),
            VehiclePoints(config, PaintColour::kBlack, 20.0));
  EXPECT_EQ(VehiclePoints(config, PaintColour::kWhite, 60.0), 0);
}

// 5 sigma of a binomial count.
double BinomialTolerance(double n, double p) { return 5.0 * std::sqrt(n * p * (1.0 - p)) + 1.0; }

TEST(ReturnModel, FogFalseReturnsAtTheModelRate) {
  LidarConfig config;  // the HDL-64E, nothing to hit: every point is the fog's
  config.weather.fog_visibility_m = 80.0;
  const LidarScene sky(TownOf({}), {});
  LidarScanStats stats;
  const auto points = Scan(sky, config, {}, 1, 1, &stats);
  const double p = FogFalseReturnProbability(config.weather, DetectionThreshold(config.materials));
  // exp(-P_min / P_fog), P_fog = pi (0.046 / 80) 0.7495 e^(-2 x 0.0489 x 3) / 9 = 1.1218e-4:
  // exp(-4e-5 / 1.1218e-4) = 0.700.
  EXPECT_NEAR(p, 0.7001, 0.001);
  const double rays = static_cast<double>(stats.rays);
  EXPECT_NEAR(static_cast<double>(points.size()), rays * p, BinomialTolerance(rays, p));
  EXPECT_EQ(stats.weather, static_cast<int64_t>(points.size()));
  for (const LidarPoint& q : points) {
    ASSERT_EQ(q.semantic, SemanticClass::kWeather);
    ASSERT_EQ(q.actor_id, -1);
    const double r = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z);
    ASSERT_GE(r, config.weather.fog_overlap_range_m - 1e-4);
    ASSERT_LT(r, 30.0);  // 3 m + Gamma(2) x 0.45 m: beyond 30 m has odds below 1e-20
  }
}

TEST(ReturnModel, RainDropReturnsAtTheModelRate) {
  LidarConfig config;
  config.weather.rain_mm_per_h = 25.0;
  const ReturnModel model(config.weather, config.materials, config.min_range_m, config.max_range_m,
                          config.attenuation_per_m);
  // The table against a direct Simpson integration of the drop density along the beam.
  const double lambda = MarshallPalmerSlopePerMm(25.0);
  EXPECT_NEAR(lambda, 4.1 * std::pow(25.0, -0.21), kTol);
  const auto density = [&](double r) {
    const double w = 0.01 + 0.002 * r;
    const double d_min = 1000.0 * w * r * std::sqrt(4e-5 / 0.02);
    return 0.25 * 3.14159265358979 * w * w * 8000.0 / lambda * std::exp(-lambda * d_min);
  };
  double simpson = 0.0;
  const int n = 2000;
  const double a = config.min_range_m, b = 10.0, h = (b - a) / n;
  for (int k = 0; k <= n; ++k)
    simpson += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * density(a + k * h);
  simpson *= h / 3.0;
  EXPECT_NEAR(model.ExpectedDrops(10.0), simpson, 1e-3 * simpson);
  const double p = 1.0 - std::exp(-model.ExpectedDrops(config.max_range_m));
  EXPECT_GT(p, 0.005);
  EXPECT_LT(p, 0.2);
  LidarScanStats stats;
  const auto points = Scan(LidarScene(TownOf({}), {}), config, {}, 1, 1, &stats);
  const double rays = static_cast<double>(stats.rays);
  EXPECT_NEAR(static_cast<double>(points.size()), rays * p, BinomialTolerance(rays, p));
  for (const LidarPoint& q : points) ASSERT_EQ(q.semantic, SemanticClass::kWeather);
}

TEST(ReturnModel, RangeNoiseGrowsWithTheAttenuation) {
  LidarConfig config = OneRing();
  config.range_stddev_m = 0.02;
  config.weather.fog_visibility_m = 400.0;
  config.weather.false_returns = false;
  // Columns within +-20 deg of the wall's normal at 20 m: sigma = 0.02 / sqrt(T(r)) with
  // T = exp(-2 alpha r), r = 20 / cos(az).
  const auto points = Scan(LidarScene(WallAt(20.0), {}), config);
  const double alpha = FogExtinctionPerM(400.0);
  double sum_sq = 0.0, sum_expected = 0.0;
  int n = 0;
  for (const LidarPoint& p : points) {
    const double az =
        p.azimuth_rad > 3.14159f ? p.azimuth_rad - 2.0 * 3.14159265358979 : double(p.azimuth_rad);
    if (std::abs(az) > 0.349) continue;
    const double true_r = 20.0 / std::cos(az);
    const double r = std::sqrt(double(p.x) * p.x + double(p.y) * p.y);
    sum_sq += (r - true_r) * (r - true_r);
    sum_expected += 0.02 * 0.02 / TwoWayTransmission(alpha, true_r);
    ++n;
  }
  ASSERT_GT(n, 100);
  // The sample variance of n normals is within 5 sigma = 5 sqrt(2 / n) of its expectation.
  EXPECT_NEAR(sum_sq / sum_expected, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_GT(sum_expected / n, 1.2 * 0.02 * 0.02);  // the noise grew by >10 % in sigma
}

// --- The weather model's definition, one ray at a time in plain scalar code -----------------

// The draws: ray r's slot k is the counter 8 r + k, hashed by Wellons' lowbias32 mixer twice,
// with a half of the (seed, tick) key before each; a uniform from its top 24 bits.
uint32_t Lowbias32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
float Draw(const WeatherKey& key, uint32_t ray, uint32_t slot, bool open) {
  const uint32_t h = Lowbias32(Lowbias32((8u * ray + slot) ^ key.k0) ^ key.k1);
  return static_cast<float>(static_cast<int32_t>(h >> 8) + (open ? 1 : 0)) * 0x1.0p-24f;
}

struct OneReturn {
  int32_t kind;
  float range, intensity, noise_scale;
};

// README, "Sensor realism": the surface's echo after the extinction, the fog's and the first
// drop's, the strongest shown.
OneReturn WeatherReturn(const ReturnModel& model, const WeatherKey& key, bool active, bool hit,
                        uint32_t ray, float range_m, float cos_incidence, float reflectivity) {
  using lidar_detail::ExpNonPositive;
  using lidar_detail::LogPositive;
  const ReturnModel::WeatherLanes& m = model.weather_lanes();
  hit = active && hit;
  const float r = hit ? range_m : 1.0f;
  const float limit = hit ? r : m.max_range_m;
  const float transmission = hit ? ExpNonPositive(m.minus_two_alpha_per_m * r) : 0.0f;
  const float rho = m.materials ? reflectivity : m.reference_reflectivity;
  const float power = rho * cos_incidence * transmission / (r * r);
  const bool detected = hit && power >= m.p_min;
  const float surface_power = detected ? power : 0.0f;
  const float scale = 1.0f / std::sqrt(transmission > 0.0f ? transmission : 1e-30f);
  float echo_power = 0.0f;
  float echo_range =
      m.fog_overlap_range_m - static_cast<float>(10.0 / 22.0) *
                                  LogPositive(Draw(key, ray, 2, true) * Draw(key, ray, 3, true));
  if (active && Draw(key, ray, 0, false) < m.fog_probability && echo_range < limit)
    echo_power = m.p_min - m.fog_mean_power * LogPositive(Draw(key, ray, 1, true));
  const float expected = -LogPositive(Draw(key, ray, 4, true));
  if (m.drop_count_max > 0.0f && active && expected < m.drop_count_max) {
    const float range = model.DropRange(expected);
    if (range < limit) {
      const float d_min =
          (m.beam_exit_m + m.beam_divergence_rad * range) * range * m.drop_d_min_per_m2;
      const float d = d_min - LogPositive(Draw(key, ray, 5, true)) / m.drop_slope_per_mm;
      const float ratio = d / d_min;
      const float drop_power = std::min(0.02f / (range * range), m.p_min * ratio * ratio);
      if (drop_power > echo_power) {
        echo_power = drop_power;
        echo_range = range;
      }
    }
  }
  const bool weather = echo_power > surface_power;
  const float shown = weather ? echo_power : surface_power;
  const float range = weather ? echo_range : range_m;
  const float x = 100.0f * shown * range * range;
  const auto level = static_cast<float>(static_cast<int>((x < 255.0f ? x : 255.0f) + 0.5f));
  // Materials off: a surface keeps CARLA's intensity cos(theta) e^(-a r), attenuated.
  const float intensity = weather || m.materials
                              ? level / 255.0f
                              : cos_incidence *
                                    ExpNonPositive(m.minus_legacy_attenuation_per_m * range_m) *
                                    transmission;
  return {weather ? 2 : (detected ? 1 : 0), range, intensity,
          weather ? 0.0f : std::min(scale, 10.0f)};
}

TEST(ReturnModel, WeatherLanesEqualTheOneRayDefinitionBitForBit) {
  const core::CounterRng inputs(5, core::RandomPurpose::kLidarNoise, 7);
  int weather = 0, surface = 0, lost = 0, avx2_batches = 0;
  for (const bool materials : {true, false}) {
    LidarConfig config;
    config.materials.enabled = materials;
    config.weather.fog_visibility_m = 60.0;
    config.weather.rain_mm_per_h = 40.0;
    const ReturnModel model(config.weather, config.materials, config.min_range_m,
                            config.max_range_m, config.attenuation_per_m);
    for (uint64_t b = 0; b < 4000; ++b) {
      const WeatherKey key = WeatherKeyOf(core::CounterRng(b, core::RandomPurpose::kLidarWeather));
      WeatherRays rays;
      for (int i = 0; i < WeatherRays::kLanes; ++i) {
        const uint64_t c = 8 * (b * WeatherRays::kLanes + static_cast<uint64_t>(i));
        rays.active[i] = inputs.Uniform(c) < 0.9 ? 1 : 0;
        rays.hit[i] = inputs.Uniform(c + 1) < 0.8 ? 1 : 0;
        rays.ray[i] = static_cast<uint32_t>(inputs.Below(c + 2, 1u << 26));
        rays.range_m[i] = static_cast<float>(inputs.Uniform(c + 3, 0.9, 100.0));
        rays.cos_incidence[i] = static_cast<float>(inputs.Uniform(c + 4));
        rays.reflectivity[i] = static_cast<float>(inputs.Uniform(c + 5, 0.02, 2.0));
      }
      WeatherRays portable = rays, avx2 = rays;
      model.EvaluateWeatherPortable(key, portable);
      const bool has_avx2 = model.EvaluateWeatherAvx2(key, avx2);
      avx2_batches += has_avx2 ? 1 : 0;
      for (int i = 0; i < WeatherRays::kLanes; ++i) {
        const OneReturn want =
            WeatherReturn(model, key, rays.active[i] != 0, rays.hit[i] != 0, rays.ray[i],
                          rays.range_m[i], rays.cos_incidence[i], rays.reflectivity[i]);
        const OneReturn got{portable.kind[i], portable.out_range_m[i], portable.intensity[i],
                            portable.noise_scale[i]};
        ASSERT_EQ(got.kind, want.kind) << "batch " << b << " lane " << i;
        ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0) << "batch " << b << " lane " << i;
        if (has_avx2) {
          const OneReturn wide{avx2.kind[i], avx2.out_range_m[i], avx2.intensity[i],
                               avx2.noise_scale[i]};
          ASSERT_EQ(std::memcmp(&wide, &want, sizeof wide), 0) << "batch " << b << " lane " << i;
        }
        weather += want.kind == 2;
        surface += want.kind == 1;
        lost += want.kind == 0;
      }
    }
  }
  // Every outcome is exercised many times (fog echoes, drops, surfaces, lost rays).
  EXPECT_GT(weather, 10000);
  EXPECT_GT(surface, 5000);
  EXPECT_GT(lost, 10000);
  std::printf("AVX2 build compared in %d of 8000 batches\n", avx2_batches);
}

TEST(ReturnModel, DropRangeInvertsTheExpectedCount) {
  LidarConfig config;
  config.weather.rain_mm_per_h = 25.0;
  const ReturnModel model(config.weather, config.materials, config.min_range_m, config.max_range_m,
                          config.attenuation_per_m);
  const float total = model.weather_lanes().drop_count_max;
  ASSERT_GT(total, 0.0f);
  EXPECT_NEAR(total, model.ExpectedDrops(config.max_range_m), 1e-6 * total);
  for (int k = 0; k < 1000; ++k) {
    const float n = total * static_cast<float>(k) / 1000.0f;
    const double range = model.DropRange(n);
    EXPECT_NEAR(model.ExpectedDrops(range), n, 2e-4 * total) << n;
    EXPECT_GE(range, config.min_range_m - 1e-6);  // min_range in float
  }
}

TEST(ReturnModel, WeatherCloudIsDeterministicAcrossThreadsAndSeeded) {
  auto traffic = lidar_scenes::MakeTrafficScene("town01", 50, 20);
  LidarConfig config;
  config.weather.fog_visibility_m = 150.0;
  config.weather.rain_mm_per_h = 10.0;
  const core::Pose2 pose = traffic.T_world_ego();
  LidarScanStats stats;
  const auto one = Scan(*traffic.scene, config, pose, 1, 9, &stats);
  const auto two = Scan(*traffic.scene, config, pose, 2, 9);
  ASSERT_GT(stats.weather, 1000);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(LidarPoint)), 0);
  const auto other_seed = Scan(*traffic.scene, config, pose, 1, 10);
  EXPECT_TRUE(other_seed.size() != one.size() ||
              std::memcmp(one.data(), other_seed.data(), one.size() * sizeof(LidarPoint)) != 0);
}

TEST(ReturnModel, PaintColoursFollowTheirShares) {
  double total = 0.0;
  for (int c = 0; c < kPaintColourCount; ++c) total += PaintShare(static_cast<PaintColour>(c));
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(PaintFromUniform(0.0), PaintColour::kWhite);
  EXPECT_EQ(PaintFromUniform(0.36), PaintColour::kBlack);
  EXPECT_EQ(PaintFromUniform(0.999), PaintColour::kOther);
  int black = 0;
  const int n = 20000;
  for (int a = 0; a < n; ++a) black += PaintForActor(5, a) == PaintColour::kBlack;
  EXPECT_NEAR(black, n * 0.19, BinomialTolerance(n, 0.19));
  EXPECT_EQ(PaintForActor(5, 17), PaintForActor(5, 17));
}

}  // namespace
}  // namespace jointsim::sim

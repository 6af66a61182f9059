// The lidar's own single-precision log, sincos and Box-Muller normals (sim/lidar/range_noise.h).

#include "sim/lidar/range_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace jointsim::sim::lidar_detail {
namespace {

TEST(RangeNoise, LogMatchesLibmOverTheUniformsRange) {
  for (int k = 1; k <= (1 << 24); k += 97) {  // every 97th 24-bit uniform, and 1.0 itself
    const float u = static_cast<float>(k) * 0x1.0p-24f;
    ASSERT_NEAR(LogPositive(u), std::log(static_cast<double>(u)),
                2e-6 * std::max(1.0, -std::log(double(u))))
        << u;
  }
  EXPECT_EQ(LogPositive(1.0f), 0.0f);
}

TEST(RangeNoise, SinCosMatchLibmOverATurn) {
  for (int k = 0; k < (1 << 24); k += 101) {
    const float t = static_cast<float>(k) * 0x1.0p-24f;
    float s, c;
    SinCosTurns(t, &s, &c);
    const double a = 2.0 * 3.14159265358979323846 * t;
    ASSERT_NEAR(s, std::sin(a), 1e-6) << t;
    ASSERT_NEAR(c, std::cos(a), 1e-6) << t;
  }
}

TEST(RangeNoise, NormalsHaveTheMomentsOfAStandardNormal) {
  const core::CounterRng rng(11, core::RandomPurpose::kLidarNoise, 2);
  std::vector<float> z(1 << 20);
  for (size_t c = 0; c < z.size(); c += 64) FillStandardNormals(rng, c, 64, z.data() + c);
  double m1 = 0, m2 = 0, m4 = 0, beyond_2 = 0;
  for (const float v : z) {
    m1 += v;
    m2 += double(v) * v;
    m4 += double(v) * v * v * v;
    beyond_2 += std::abs(v) > 2.0f;
  }
  const double n = static_cast<double>(z.size());
  EXPECT_NEAR(m1 / n, 0.0, 0.005);
  EXPECT_NEAR(m2 / n, 1.0, 0.005);
  EXPECT_NEAR(m4 / n, 3.0, 0.05);            // kurtosis of a normal
  EXPECT_NEAR(beyond_2 / n, 0.0455, 0.002);  // P(|z| > 2)
}

TEST(RangeNoise, AValueDependsOnItsRayNumberOnly) {
  const core::CounterRng rng(3, core::RandomPurpose::kLidarNoise, 0);
  float whole[65], odd_start[65], one[2];
  FillStandardNormals(rng, 64, 64, whole);
  FillStandardNormals(rng, 65, 63, odd_start);  // starts on the sine half of a pair
  for (int k = 0; k < 63; ++k) EXPECT_EQ(odd_start[k], whole[k + 1]);
  FillStandardNormals(rng, 64 + 17, 1, one);
  EXPECT_EQ(one[0], whole[17]);
}

// The definition, one ray at a time: ray r takes the cosine (r even) or the sine (r odd) of the
// Box-Muller transform of draw r / 2, computed in scalar code.
float NormalOfRay(const core::CounterRng& rng, uint64_t ray) {
  const uint64_t bits = rng.Bits(ray >> 1);
  const float u1 = (static_cast<float>(static_cast<int32_t>(bits >> 40)) + 1.0f) * 0x1.0p-24f;
  const float u2 = static_cast<float>(static_cast<int32_t>((bits >> 16) & 0xFFFFFFu)) * 0x1.0p-24f;
  volatile float log_u1 = LogPositive(u1);  // volatile: keep this one scalar
  const float radius = std::sqrt(-2.0f * log_u1);
  float s, c;
  SinCosTurns(u2, &s, &c);
  return radius * ((ray & 1) ? s : c);
}

TEST(RangeNoise, ColumnsEqualTheOneRayDefinitionBitForBit) {
  const core::CounterRng rng(5, core::RandomPurpose::kLidarNoise, 1);
  // Column sizes across the 32-pair passes, from even and odd first rays.
  for (const int count : {1, 2, 63, 64, 65, 128, 129, 512}) {
    for (const uint64_t first : {0ull, 1ull, 64ull * 1041ull, 77ull}) {
      std::vector<float> out(static_cast<size_t>(count) + 1, -99.0f);
      FillStandardNormals(rng, first, count, out.data());
      for (int k = 0; k < count; ++k) {
        const float want = NormalOfRay(rng, first + static_cast<uint64_t>(k));
        ASSERT_EQ(std::memcmp(&out[static_cast<size_t>(k)], &want, sizeof want), 0)
            << "count " << count << " first " << first << " k " << k << ": "
            << out[static_cast<size_t>(k)] << " vs " << want;
      }
    }
  }
}

}  // namespace
}  // namespace jointsim::sim::lidar_detail

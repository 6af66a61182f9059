// The lidar's single-precision exp against libm, and the eight-lane forms of its log and exp
// against the one-float forms, lane by lane and bit for bit (sim/lidar/float_math.h).

#include "sim/lidar/float_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/random.h"

#pragma GCC diagnostic ignored "-Wpsabi"  // eight-lane vectors by value: see float_math.h

namespace jointsim::sim::lidar_detail {
namespace {

TEST(FloatMath, ExpMatchesLibmOverItsRange) {
  double worst = 0.0;
  for (int k = 0; k <= 870000; ++k) {
    const float x = -static_cast<float>(k) * 1e-4f;
    const double want = std::exp(static_cast<double>(x));
    const double rel = std::abs(ExpNonPositive(x) - want) / want;
    // 2^f's series and float rounding (2.5e-7), and x log2(e) rounded to a float (half an ulp
    // of |x| log2(e), times ln 2: 6e-8 |x|) with log2(e)'s own rounding (3e-8 |x|).
    ASSERT_LE(rel, 2.5e-7 + 1.2e-7 * std::abs(x)) << x;
    worst = std::max(worst, rel);
  }
  EXPECT_EQ(ExpNonPositive(0.0f), 1.0f);
  EXPECT_GT(ExpNonPositive(-1000.0f), 0.0f);  // clamped at -87: a normal float, not 0 or NaN
  EXPECT_LT(ExpNonPositive(-1000.0f), 2e-38f);
  EXPECT_GT(worst, 1e-8);  // the bound is not vacuous: the approximation is not libm itself
}

TEST(FloatMath, EightLanesEqualOneFloatAtATime) {
  const core::CounterRng rng(21, core::RandomPurpose::kLidarNoise, 0);
  for (int batch = 0; batch < 20000; ++batch) {
    float logs_in[8], exps_in[8];
    for (int i = 0; i < 8; ++i) {
      const uint64_t c = static_cast<uint64_t>(batch) * 8 + static_cast<uint64_t>(i);
      logs_in[i] = static_cast<float>(std::ldexp(1.0 - rng.Uniform(2 * c), -(batch % 30)));
      exps_in[i] = static_cast<float>(-100.0 * rng.Uniform(2 * c + 1));
    }
    Floats8 logs, exps;
    std::memcpy(&logs, logs_in, sizeof logs);
    std::memcpy(&exps, exps_in, sizeof exps);
    const Floats8 log_lanes = LogPositive(logs), exp_lanes = ExpNonPositive(exps);
    for (int i = 0; i < 8; ++i) {
      const float log_one = LogPositive(logs_in[i]), exp_one = ExpNonPositive(exps_in[i]);
      ASSERT_EQ(std::memcmp(&log_one, &log_lanes[i], sizeof log_one), 0) << logs_in[i];
      ASSERT_EQ(std::memcmp(&exp_one, &exp_lanes[i], sizeof exp_one), 0) << exps_in[i];
    }
  }
}

}  // namespace
}  // namespace jointsim::sim::lidar_detail

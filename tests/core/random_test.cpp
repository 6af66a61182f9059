#include "core/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace jointsim::core {
namespace {

TEST(CounterRng, SameKeySameNumbersInAnyOrder) {
  const CounterRng a(42, RandomPurpose::kSpawn);
  const CounterRng b(42, RandomPurpose::kSpawn);
  std::vector<double> forward, backward(1000);
  for (uint64_t i = 0; i < 1000; ++i) forward.push_back(a.Uniform(i));
  for (uint64_t i = 1000; i-- > 0;) backward[i] = b.Uniform(i);
  EXPECT_EQ(forward, backward);
}

TEST(CounterRng, PurposesAndSeedsAreIndependentStreams) {
  const CounterRng spawn(42, RandomPurpose::kSpawn);
  const CounterRng route(42, RandomPurpose::kRouteChoice);
  const CounterRng other_seed(43, RandomPurpose::kSpawn);
  int equal = 0;
  for (uint64_t i = 0; i < 1000; ++i) {
    equal += spawn.Bits(i) == route.Bits(i);
    equal += spawn.Bits(i) == other_seed.Bits(i);
  }
  EXPECT_EQ(equal, 0);
}

TEST(CounterRng, UniformAndNormalMoments) {
  const CounterRng rng(7, RandomPurpose::kLidarNoise);
  const int n = 200000;
  double sum_u = 0, sum_z = 0, sum_z2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform(static_cast<uint64_t>(i));
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum_u += u;
    const double z = rng.Normal(static_cast<uint64_t>(i));
    sum_z += z;
    sum_z2 += z * z;
  }
  // Standard errors: uniform mean 0.29/sqrt(n) = 6.5e-4; normal mean 2.2e-3; variance 3.2e-3.
  EXPECT_NEAR(sum_u / n, 0.5, 0.003);
  EXPECT_NEAR(sum_z / n, 0.0, 0.01);
  EXPECT_NEAR(sum_z2 / n, 1.0, 0.015);
}

TEST(CounterRng, BelowCoversRangeEvenly) {
  const CounterRng rng(1, RandomPurpose::kRouteChoice);
  std::vector<int> counts(3, 0);
  for (uint64_t i = 0; i < 30000; ++i) ++counts[rng.Below(i, 3)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 300);  // 3.5 sigma
}

}  // namespace
}  // namespace jointsim::core

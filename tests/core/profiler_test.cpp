#include "core/profiler.h"

#include <gtest/gtest.h>

namespace jointsim::core {
namespace {

TEST(StageProfiler, NearestRankStatistics) {
  StageProfiler profiler;
  const int a = profiler.AddStage("a");
  const int b = profiler.AddStage("b");
  for (int i = 1; i <= 100; ++i) profiler.Record(a, static_cast<double>(i));
  profiler.Record(b, 2.5);
  const auto stats = profiler.Stats();
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].name, "a");
  EXPECT_EQ(stats[0].samples, 100u);
  EXPECT_DOUBLE_EQ(stats[0].mean_ms, 50.5);
  EXPECT_DOUBLE_EQ(stats[0].p50_ms, 50.0);
  EXPECT_DOUBLE_EQ(stats[0].p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(stats[0].max_ms, 100.0);
  EXPECT_DOUBLE_EQ(stats[1].p99_ms, 2.5);
}

}  // namespace
}  // namespace jointsim::core

// The run-loop recorder: frames on the selected ticks under frames/, named by view and tick,
// old frames of the same views cleared, the videos when ffmpeg is there, the time in the profile.

#include "sim/render/frame_recorder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sim/metrics/ego_evaluation.h"
#include "sim/world.h"
#include "tests/sim/traffic_scenario.h"

namespace jointsim::sim {
namespace {

class FrameRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("jointsim_frames_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

Scenario SmallRender() {
  Scenario sc = testing::TrafficScenario("frame_recorder", "straight", 2, 3, 1.0);
  sc.render.enabled = true;
  sc.render.every_ticks = 2;
  sc.render.width_px = 64;
  sc.render.height_px = 48;
  return sc;
}

TEST_F(FrameRecorderTest, WritesTheSelectedTicksOfEveryView) {
  World world(SmallRender());
  std::filesystem::create_directories(dir_ / "frames");
  const auto stale = dir_ / "frames" / "bev_000099.png";
  std::ofstream(stale) << "old";
  const auto other = dir_ / "frames" / "notes.txt";
  std::ofstream(other) << "kept";
  core::StageProfiler profiler;
  EgoEvaluator evaluator(EgoEvaluationContextOf(world));
  const auto recorder = FrameRecorder::ForRun(world, profiler, false, dir_);
  ASSERT_NE(recorder, nullptr);
  EXPECT_FALSE(std::filesystem::exists(stale));  // an earlier run's frame
  EXPECT_TRUE(std::filesystem::exists(other));
  for (int k = 0; k < 5; ++k) {
    const TickRecord& record = world.Step();
    recorder->Record(world, record, evaluator.Evaluate(record));
  }
  EXPECT_EQ(recorder->frame_ticks(), (std::vector<int64_t>{0, 2, 4}));
  for (const int64_t tick : {0, 2, 4}) {
    EXPECT_TRUE(std::filesystem::exists(recorder->FramePath(RenderView::kBev, tick)));
    EXPECT_TRUE(std::filesystem::exists(recorder->FramePath(RenderView::kChase, tick)));
  }
  EXPECT_EQ(recorder->FramePath(RenderView::kChase, 4).filename(), "chase_000004.png");
  EXPECT_FALSE(std::filesystem::exists(recorder->FramePath(RenderView::kBev, 1)));
  recorder->Finish(true);
  if (!FindOnPath("ffmpeg").empty()) {
    EXPECT_GT(std::filesystem::file_size(dir_ / "frames" / "bev.mp4"), 0u);
    EXPECT_GT(std::filesystem::file_size(dir_ / "frames" / "chase.mp4"), 0u);
  }
  bool timed = false;
  for (const auto& s : profiler.Stats()) {
    if (s.name == "render.bev") timed = s.samples == 3;
  }
  EXPECT_TRUE(timed);
}

TEST_F(FrameRecorderTest, OffWithoutABlockUnlessForced) {
  Scenario sc = SmallRender();
  sc.render.enabled = false;
  World world(sc);
  core::StageProfiler profiler;
  EXPECT_EQ(FrameRecorder::ForRun(world, profiler, false, dir_), nullptr);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "frames"));
  EXPECT_NE(FrameRecorder::ForRun(world, profiler, true, dir_), nullptr);
}

TEST(FrameRecorder, VideoRateAndPathLookup) {
  EXPECT_DOUBLE_EQ(VideoFrameRate(0.05, 10), 2.0);
  EXPECT_DOUBLE_EQ(VideoFrameRate(0.05, 1), 20.0);
  EXPECT_FALSE(FindOnPath("sh").empty());
  EXPECT_TRUE(FindOnPath("no-such-program-jointsim").empty());
}

}  // namespace
}  // namespace jointsim::sim

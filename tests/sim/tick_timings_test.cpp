#include "sim/output/tick_timings.h"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

namespace jointsim::sim {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(TickTimingsWriter, OneRowPerTickWithGapsAndLateStages) {
  core::StageProfiler profiler;
  const int every_tick = profiler.AddStage("tick");
  const int every_other = profiler.AddStage("lidar");
  TickTimingsWriter writer;
  // Tick 1: both stages; tick 2: the lidar twice (summed), a stage added late; tick 3: only
  // "tick" ran.
  profiler.Record(every_tick, 1.5);
  profiler.Record(every_other, 0.25);
  writer.Append(1, 0.05, profiler);
  const int late = profiler.AddStage("render");
  profiler.Record(every_tick, 2.0);
  profiler.Record(every_other, 0.5);
  profiler.Record(every_other, 0.125);
  profiler.Record(late, 3.0);
  writer.Append(2, 0.10, profiler);
  profiler.Record(every_tick, 1.0);
  writer.Append(3, 0.15, profiler);

  std::ostringstream csv;
  writer.WriteCsv(csv, profiler);
  const auto lines = Lines(csv.str());
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "tick,time_s,tick,lidar,render");
  EXPECT_EQ(lines[1], "1,0.05,1.5000,0.2500,");
  EXPECT_EQ(lines[2], "2,0.10,2.0000,0.6250,3.0000");
  EXPECT_EQ(lines[3], "3,0.15,1.0000,,");
}

}  // namespace
}  // namespace jointsim::sim

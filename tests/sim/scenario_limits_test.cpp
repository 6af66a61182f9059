// Tests for the scenario limits (ScenarioLimits in sim/scenario/scenario.h): ticks, speeds, the
// vehicle models' top speeds, lidar rays per tick, and the warnings of ScenarioWarnings.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace jointsim::sim {
namespace {

std::string LoadError(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenarioText(text, "bad.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(ScenarioLimits, TicksAboveTheLimitNameDurationNotBadAlloc) {
  EXPECT_EQ(LoadError("name: d\nduration_s: 1e12\n"),
            "bad.yaml:2:1: key 'duration_s': duration_s 1e+12 s at dt_s 0.05 s is 2e+13 ticks, "
            "above the limit of 2000000 ticks (27.8 h at dt_s 0.05)");
  // The limit itself is allowed: 100000 s at 0.05 s is exactly 2,000,000 ticks.
  EXPECT_NO_THROW(LoadScenarioText("name: d\nduration_s: 100000\n", "ok.yaml"));
  // A small dt_s reaches the limit too, and is named when duration_s is not written.
  EXPECT_EQ(LoadError("name: d\ndt_s: 0.00001\n"),
            "bad.yaml:2:1: key 'dt_s': duration_s 60 s at dt_s 1e-05 s is 6e+06 ticks, above "
            "the limit of 2000000 ticks (27.8 h at dt_s 0.05)");
}

TEST(ScenarioLimits, SpeedsAboveThePhysicalBound) {
  const std::string bound =
      "must be in [0, 70] m/s (the scenario limit: 252 km/h, above every vehicle model), got ";
  EXPECT_EQ(LoadError("name: s\nego:\n  initial_speed_mps: 200\n"),
            "bad.yaml:3:3: key 'ego.initial_speed_mps': initial_speed_mps " + bound + "200");
  EXPECT_EQ(LoadError("name: s\nactors:\n  - {name: a, lane: 0, speed_mps: 71}\n"),
            "bad.yaml:3:24: key 'actors.0.speed_mps': speed_mps " + bound + "71");
  EXPECT_EQ(LoadError("name: s\nactors: [{name: a, lane: 0}]\n"
                      "events: [{at_s: 1, actor: a, action: set_speed, speed_mps: 90}]\n"),
            "bad.yaml:3:49: key 'events.0.speed_mps': speed_mps " + bound + "90");
}

TEST(ScenarioLimits, SpeedsBeyondTheVehicleModel) {
  EXPECT_EQ(LoadError("name: s\nego:\n  model: truck\n  initial_speed_mps: 40\n"),
            "bad.yaml:4:3: key 'ego.initial_speed_mps': initial_speed_mps 40 m/s is beyond what "
            "the truck model can do (top speed 30 m/s)");
  EXPECT_EQ(LoadError("name: s\nactors:\n  - {name: a, model: van, lane: 0, speed_mps: 50}\n"),
            "bad.yaml:3:36: key 'actors.0.speed_mps': speed_mps 50 m/s is beyond what the van "
            "model can do (top speed 44 m/s)");
  EXPECT_NO_THROW(LoadScenarioText("name: s\nego: {model: sedan, initial_speed_mps: 60}\n", "ok"));
}

TEST(ScenarioLimits, LidarRaysPerTickNeedAllowExpensive) {
  const std::string lidar = "name: l\nlidar:\n  pattern: uniform\n  channels: 512\n";
  EXPECT_EQ(LoadError(lidar + "  columns: 36000\n"),
            "bad.yaml:5:3: key 'lidar.columns': 512 x 36000 = 18432000 lidar rays per tick "
            "(about 1.8 s of ray casting per tick at 100 ns per ray), above the limit of 1e+06; "
            "set lidar.allow_expensive: true to run it anyway");
  const Scenario allowed =
      LoadScenarioText(lidar + "  columns: 36000\n  allow_expensive: true\n", "big.yaml");
  const std::vector<std::string> warnings = ScenarioWarnings(allowed);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "big.yaml:5:3: key 'lidar.columns': warning: 512 x 36000 = 18432000 lidar rays per "
            "tick (about 1.8 s of ray casting per tick at 100 ns per ray), allowed by "
            "allow_expensive: expect about 36.864 s of wall time per simulated second (one "
            "thread)");
  // The default HDL-64E (64 x 1042) is far below the limit and warns of nothing.
  EXPECT_TRUE(ScenarioWarnings(LoadScenarioText("name: l\nlidar:\n", "ok.yaml")).empty());
  EXPECT_DOUBLE_EQ(LidarRaysPerTick(LidarConfig{}), 64.0 * 1042.0);
}

TEST(ScenarioLimits, EventAfterTheEndIsAWarning) {
  const Scenario s = LoadScenarioText(
      "name: e\nduration_s: 20\nactors: [{name: a, lane: 0}]\nevents:\n"
      "  - {at_s: 30, actor: a, action: brake}\n  - {at_s: 5, actor: a, action: brake}\n",
      "late.yaml");
  const std::vector<std::string> warnings = ScenarioWarnings(s);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "late.yaml:5:6: key 'events.0.at_s': warning: at_s 30 s is after the run's last tick "
            "(t = 19.95 s of duration_s 20 s): the event never happens");
  // The last tick (t = 19.95 s) still applies an event; one at the end itself never happens.
  const auto warnings_at = [](const std::string& at_s) {
    return ScenarioWarnings(LoadScenarioText(
        "name: e\nduration_s: 20\nactors: [{name: a, lane: 0}]\nevents: [{at_s: " + at_s +
            ", actor: a, action: brake}]\n",
        "e.yaml"));
  };
  EXPECT_TRUE(warnings_at("19.95").empty());
  EXPECT_EQ(warnings_at("20").size(), 1u);
}

}  // namespace
}  // namespace jointsim::sim

// The cost of a lidar and the warnings about a scenario that loads but is probably not what its
// author meant (ScenarioWarnings): both need the whole scenario, not one section.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/scenario/yaml_reader.h"

namespace jointsim::sim {
namespace {

constexpr int kHdl64eRings = 64;

std::string Warning(const Scenario& scenario, const std::string& key_path,
                    const std::string& message) {
  return MakeScenarioError(scenario, key_path, "warning: " + message).what();
}

/// The key a lidar warning is reported at: the one that made it expensive, if it was written.
std::string LidarKey(const Scenario& scenario) {
  for (const char* key : {"lidar.columns", "lidar.channels", "lidar.allow_expensive"}) {
    if (scenario.marks.count(key) || scenario.override_origins.count(key)) return key;
  }
  return "lidar";
}

/// The key path of events[sorted_index].at_s as written: events are sorted by at_s after
/// reading, so the written index is the one whose at_s key is nearest below the event's line.
std::string EventAtKey(const Scenario& scenario, size_t sorted_index) {
  const int line = scenario.events[sorted_index].line;
  std::string best = "events." + std::to_string(sorted_index) + ".at_s";
  int best_distance = -1;
  for (size_t k = 0; k < scenario.events.size(); ++k) {
    const std::string key = "events." + std::to_string(k) + ".at_s";
    const int distance = scenario.MarkOf(key).line - line;
    if (distance >= 0 && (best_distance < 0 || distance < best_distance)) {
      best = key;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace

double LidarRaysPerTick(const LidarConfig& lidar) {
  const int rings = lidar.pattern == BeamPatternKind::kHdl64e ? kHdl64eRings : lidar.channels;
  return static_cast<double>(rings) * static_cast<double>(lidar.columns);
}

std::string LidarCostText(const LidarConfig& lidar) {
  const int rings = lidar.pattern == BeamPatternKind::kHdl64e ? kHdl64eRings : lidar.channels;
  const double rays = LidarRaysPerTick(lidar);
  char text[200];
  std::snprintf(text, sizeof text,
                "%d x %d = %.0f lidar rays per tick (about %.2g s of ray casting per tick at "
                "%.0f ns per ray)",
                rings, lidar.columns, rays, rays * ScenarioLimits::kLidarNsPerRay * 1e-9,
                ScenarioLimits::kLidarNsPerRay);
  return text;
}

std::vector<std::string> ScenarioWarnings(const Scenario& scenario) {
  std::vector<std::string> warnings;
  // Tick k applies the events due by t = k dt_s; the last tick is the run's last chance.
  const auto ticks = static_cast<double>(std::llround(scenario.duration_s / scenario.dt_s));
  const double last_tick_s = std::max(0.0, ticks - 1) * scenario.dt_s;
  for (size_t i = 0; i < scenario.events.size(); ++i) {
    const EventConfig& event = scenario.events[i];
    if (event.at_s <= last_tick_s + 1e-9) continue;
    warnings.push_back(Warning(
        scenario, EventAtKey(scenario, i),
        "at_s " + detail::FormatNumber(event.at_s) + " s is after the run's last tick (t = " +
            detail::FormatNumber(last_tick_s) + " s of duration_s " +
            detail::FormatNumber(scenario.duration_s) + " s): the event never happens"));
  }
  const double rays = LidarRaysPerTick(scenario.lidar);
  if (scenario.UsesLidar() && rays > ScenarioLimits::kMaxLidarRaysPerTick) {
    const double seconds_per_simulated_second =
        rays * ScenarioLimits::kLidarNsPerRay * 1e-9 / scenario.dt_s;
    warnings.push_back(Warning(scenario, LidarKey(scenario),
                               LidarCostText(scenario.lidar) +
                                   ", allowed by allow_expensive: " + "expect about " +
                                   detail::FormatNumber(seconds_per_simulated_second) +
                                   " s of wall time per simulated second (one thread)"));
  }
  return warnings;
}

}  // namespace jointsim::sim

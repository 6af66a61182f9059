#include "tests/fuzz/scenario_input.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "sim/run.h"
#include "sim/scenario/scenario.h"

namespace jointsim::fuzz {
namespace {

[[noreturn]] void Fail(const char* what, const std::string& message) {
  std::fprintf(stderr, "fuzz: %s: %s\n", what, message.c_str());
  std::abort();
}

}  // namespace

void CheckScenarioInput(std::string_view text) {
  const std::string path(kFuzzPath);
  try {
    sim::Scenario scenario = sim::LoadScenarioText(std::string(text), path);
    // The lidar scene (Embree) and the renderer are left out, and the two CARLA towns are
    // validated as the small junction town: see the header.
    scenario.lidar_block = false;
    scenario.perception.source = sim::PerceptionSource::kGroundTruth;
    if (scenario.town.preset == "town01" || scenario.town.preset == "town10") {
      scenario.town.preset = "junction";
    }
    sim::ValidateScenario(scenario);
  } catch (const sim::ScenarioError& e) {
    const std::string message = e.what();
    if (message.rfind(path, 0) != 0 && message.rfind("--set", 0) != 0) {
      Fail("ScenarioError without its location", message);
    }
  } catch (const std::exception& e) {
    Fail("an exception other than ScenarioError", e.what());
  } catch (...) {
    Fail("a non-standard exception", "(unknown)");
  }
}

}  // namespace jointsim::fuzz

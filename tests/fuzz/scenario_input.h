#pragma once
// The property the scenario fuzzer checks on every input, shared by the libFuzzer target
// (scenario_fuzzer.cpp) and the replay of committed inputs in the normal build (replay_main.cpp).

#include <string_view>

namespace jointsim::fuzz {

/// The label errors about a fuzzed input must start with ("FILE:LINE:COL: ..." or "FILE: ...").
inline constexpr std::string_view kFuzzPath = "fuzz.yaml";

/// YAML text in: a loaded, validated scenario or a ScenarioError that names kFuzzPath. Anything
/// else (another exception, an error without its location) aborts, so libFuzzer reports it; a
/// crash, hang or leak is caught by the sanitizers and libFuzzer's own limits.
/// Validation runs without the lidar scene and renderer (their set-up is slow and reads no
/// scenario key that the loader has not already checked), and a town01 or town10 scenario is
/// validated on the small `junction` town: building a CARLA town takes 8 s under the
/// sanitizers, which would leave the fuzzer at one input every few seconds. The spawn,
/// route and overlap checks run all the same (the CI scenarios validate the real towns).
void CheckScenarioInput(std::string_view text);

}  // namespace jointsim::fuzz

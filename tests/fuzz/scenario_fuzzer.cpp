// libFuzzer entry point over the scenario loader and validator (scripts/fuzz builds and runs it).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tests/fuzz/scenario_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  jointsim::fuzz::CheckScenarioInput(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}

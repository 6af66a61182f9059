// Replays fuzz inputs through the same check as the fuzzer, in the normal build (ctest
// fuzz_regressions): every file named, or every file in a folder named, must pass
// CheckScenarioInput (which aborts otherwise, naming the error).
//
// Usage: fuzz_replay PATH...

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/scenario_input.h"

namespace {

std::vector<std::filesystem::path> InputFiles(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(path)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  int replayed = 0;
  for (int i = 1; i < argc; ++i) {
    for (const auto& file : InputFiles(argv[i])) {
      std::ifstream in(file, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      std::fprintf(stderr, "replay %s\n", file.c_str());
      jointsim::fuzz::CheckScenarioInput(text.str());
      ++replayed;
    }
  }
  std::printf("fuzz_replay: %d inputs, none crashed\n", replayed);
  return replayed > 0 ? 0 : 1;
}

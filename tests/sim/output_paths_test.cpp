// Untrusted names never climb out of the output folder: a run writes only under --out (or
// out/<name>); the scenario name, frame and cloud file names are checked or made from numbers.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/scenario/scenario.h"
#include "sim/sensing/save_clouds.h"

namespace jointsim::sim {
namespace {

bool NameRefused(const std::string& yaml_name) {
  try {
    LoadScenarioText("name: " + yaml_name + "\n", "n.yaml");
  } catch (const ScenarioError& e) {
    return std::string(e.what()).find("must be a plain directory name") != std::string::npos;
  }
  return false;
}

TEST(OutputPaths, ScenarioNamesCannotClimbOut) {
  for (const char* name :
       {"a/b", "../x", "\"..\"", "\".\"", "/etc", "\"..\\0\"", "\"a\\nb\"", "\"x\\t\""}) {
    EXPECT_TRUE(NameRefused(name)) << name;
  }
  EXPECT_FALSE(NameRefused("town01_lidar.v2"));
  EXPECT_FALSE(NameRefused("\"...\""));  // a plain (odd) folder name, inside out/
}

TEST(OutputPaths, CloudFilesStayInTheCloudsFolder) {
  const std::filesystem::path out = "/tmp/out_dir";
  for (const int64_t tick : {int64_t{0}, int64_t{123456789}, int64_t{-1}, INT64_MAX}) {
    const std::filesystem::path stem = CloudFrameStem(out, tick);
    EXPECT_EQ(stem.parent_path(), out / "clouds") << tick;
    EXPECT_EQ(stem.filename().string().rfind("frame_", 0), 0u) << tick;
  }
}

}  // namespace
}  // namespace jointsim::sim

// Tests for sim/sensing/save_clouds: the --save-clouds list and the frame file names.

#include "sim/sensing/save_clouds.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace jointsim::sim {
namespace {

TEST(ParseTickSelection, TicksRangesAndAll) {
  const TickSelection s = ParseTickSelection("0,100,200-210");
  EXPECT_FALSE(s.empty());
  EXPECT_TRUE(s.Contains(0));
  EXPECT_FALSE(s.Contains(1));
  EXPECT_TRUE(s.Contains(100));
  EXPECT_FALSE(s.Contains(199));
  EXPECT_TRUE(s.Contains(200));
  EXPECT_TRUE(s.Contains(205));
  EXPECT_TRUE(s.Contains(210));
  EXPECT_FALSE(s.Contains(211));
  EXPECT_FALSE(s.Contains(-1));  // before the first scan
  const TickSelection all = ParseTickSelection("all");
  EXPECT_TRUE(all.all);
  EXPECT_TRUE(all.Contains(123456));
  EXPECT_TRUE(ParseTickSelection("7-7").Contains(7));
  EXPECT_TRUE(TickSelection{}.empty());
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseTickSelection(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for '" << text << "'";
  return "";
}

TEST(ParseTickSelection, BadValuesNameTheItem) {
  EXPECT_EQ(ErrorOf(""), "--save-clouds: empty list");
  EXPECT_EQ(ErrorOf("1,x"),
            "--save-clouds: 'x' is not a tick (an integer >= 0), a range A-B or 'all'");
  EXPECT_EQ(ErrorOf("1,,2"),
            "--save-clouds: '' is not a tick (an integer >= 0), a range A-B or 'all'");
  EXPECT_EQ(ErrorOf("-5"),
            "--save-clouds: '-5' is not a tick (an integer >= 0), a range A-B or 'all'");
  EXPECT_EQ(ErrorOf("3-"),
            "--save-clouds: '3-' is not a tick (an integer >= 0), a range A-B or 'all'");
  EXPECT_EQ(ErrorOf("1.5"),
            "--save-clouds: '1.5' is not a tick (an integer >= 0), a range A-B or 'all'");
  EXPECT_EQ(ErrorOf("1-2-3"),
            "--save-clouds: '1-2-3' is not a tick (an integer >= 0), a range A-B or 'all'");
  EXPECT_EQ(ErrorOf("10-2"), "--save-clouds: range '10-2' ends before it starts");
  EXPECT_EQ(ErrorOf("ALL"),
            "--save-clouds: 'ALL' is not a tick (an integer >= 0), a range A-B or 'all'");
}

TEST(CloudFrameStem, SixDigitTick) {
  EXPECT_EQ(CloudFrameStem("out/x", 42), std::filesystem::path("out/x/clouds/frame_000042"));
  EXPECT_EQ(CloudFrameStem("o", 1234567).filename(), "frame_1234567");
}

}  // namespace
}  // namespace jointsim::sim

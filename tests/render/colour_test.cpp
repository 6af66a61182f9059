// Colour maps: Turbo's ends and middle, the height ramp's order, one distinct colour per label.

#include "sim/render/colour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

namespace jointsim::sim {
namespace {

TEST(Colour, TurboEndsAndMiddle) {
  // Turbo runs from near-black violet through blue, cyan and green-yellow to dark red.
  const Rgba low = TurboColour(0.0), blue = TurboColour(0.15), mid = TurboColour(0.5);
  const Rgba high = TurboColour(1.0);
  EXPECT_LT(std::max({low.r, low.g, low.b}), 60);
  EXPECT_GT(blue.b, 200);
  EXPECT_GT(mid.g, 200);
  EXPECT_GT(high.r, 120);
  EXPECT_LT(std::max(high.g, high.b), 30);
  EXPECT_EQ(TurboColour(-1.0), TurboColour(0.0));  // clamped
  EXPECT_EQ(TurboColour(2.0), TurboColour(1.0));
}

TEST(Colour, HeightRampRunsFromBlueToRed) {
  const Rgba ground = HeightColour(0.0), roof = HeightColour(kHeightRampMaxM);
  EXPECT_GT(ground.b, ground.r);  // blue at the ground
  EXPECT_GT(roof.r, roof.b);      // red at the top
  EXPECT_EQ(HeightColour(-10.0), HeightColour(kHeightRampMinM));
  EXPECT_EQ(HeightColour(50.0), roof);
}

TEST(Colour, EveryLabelHasItsOwnColour) {
  std::set<std::tuple<int, int, int>> seen;
  for (int c = 0; c <= static_cast<int>(SemanticClass::kVehicle); ++c) {
    const Rgba rgba = LabelColour(static_cast<SemanticClass>(c));
    seen.insert({rgba.r, rgba.g, rgba.b});
  }
  EXPECT_EQ(seen.size(), 9u);
}

TEST(Colour, EgoStandsApartFromTheOtherVehicles) {
  for (int id = 1; id < 20; ++id) EXPECT_NE(VehicleColour(id, false), VehicleColour(0, true));
  EXPECT_NE(SignalColour(SignalState::kRed), SignalColour(SignalState::kGreen));
  EXPECT_NE(MeshColour(SemanticClass::kRoad, RenderView::kBev),
            MeshColour(SemanticClass::kRoad, RenderView::kChase));
}

}  // namespace
}  // namespace jointsim::sim

// The map filter (perception/map_filter.h): the drivable area holds every point within a lane's
// half width plus the margin of its centre line and nothing farther than half a cell's diagonal
// beyond; detections are dropped by their box centre in the world, in order.

#include "perception/map_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/polyline.h"

namespace jointsim::perception {
namespace {

// An L of two lanes: east along y = 0 from x = 0 to 100, then north along x = 100 to y = 60,
// and a diagonal lane from (20, 40) to (70, 90), all 3.5 m wide.
std::vector<LaneStrip> Lanes() {
  return {{{{0.0, 0.0}, {100.0, 0.0}, {100.0, 60.0}}, 3.5}, {{{20.0, 40.0}, {70.0, 90.0}}, 3.5}};
}

// The exact distance, by the lane polylines' projection (core::Polyline).
double DistanceToLanes(const Eigen::Vector2d& p, const std::vector<LaneStrip>& lanes) {
  double best = 1e9;
  for (const LaneStrip& lane : lanes)
    best = std::min(best, core::Polyline(lane.centre).Project(p).distance_m);
  return best;
}

TEST(MapFilter, AreaHoldsTheReachAndNothingBeyondHalfACellDiagonal) {
  const std::vector<LaneStrip> lanes = Lanes();
  const double margin = 2.0, cell = 0.5;
  const DrivableArea area(lanes, margin, cell);
  const double reach = 0.5 * 3.5 + margin;
  const double slack = 0.5 * std::sqrt(2.0) * cell;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-20.0, 120.0), y(-20.0, 110.0);
  int inside = 0, outside = 0;
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Vector2d p(x(rng), y(rng));
    const double d = DistanceToLanes(p, lanes);
    if (d <= reach) {
      ASSERT_TRUE(area.Contains(p)) << p.transpose() << " at " << d << " m";
      ++inside;
    } else if (d > reach + 2.0 * slack) {  // the point's cell centre is > reach + slack away
      ASSERT_FALSE(area.Contains(p)) << p.transpose() << " at " << d << " m";
      ++outside;
    }
  }
  EXPECT_GT(inside, 10000);
  EXPECT_GT(outside, 100000);
  // The set cells' area is the lanes' strips (3 straight runs of 100 + 60 + 70.7 m, 7.5 m
  // wide, with round ends) within the half-diagonal slack of their boundary.
  const double strips = (100.0 + 60.0 + 50.0 * std::sqrt(2.0)) * 2.0 * reach;
  const double set_area = static_cast<double>(area.set_cells()) * cell * cell;
  EXPECT_GT(set_area, strips);
  EXPECT_LT(set_area, strips * 1.25);
}

TEST(MapFilter, KeepsBoxesOnTheRoadInOrderAndDropsTheRest) {
  const DrivableArea area(Lanes(), 2.0, 0.5);
  const core::Pose2 T_world_ego{50.0, 0.0, 0.5 * core::kPi};  // facing north
  auto fit_at = [](double x_ego, double y_ego, int id) {
    BoxFit fit;
    fit.box.centre = {x_ego, y_ego};
    fit.num_points = id;
    return fit;
  };
  // Ego frame x forward (north), y left (west): world = (50 - y_ego, x_ego).
  std::vector<BoxFit> boxes = {
      fit_at(0.0, -20.0, 1),  // world (70, 0): on the lane
      fit_at(5.0, 0.0, 2),    // world (50, 5): 5 m off the centre line, 3.25 m off its edge
      fit_at(3.5, 10.0, 3),   // world (40, 3.5): within the margin
      fit_at(30.0, -50.0, 4)  // world (100, 30): on the northbound lane
  };
  EXPECT_EQ(FilterByMap(area, T_world_ego, boxes), 1);
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_EQ(boxes[0].num_points, 1);
  EXPECT_EQ(boxes[1].num_points, 3);
  EXPECT_EQ(boxes[2].num_points, 4);
}

TEST(MapFilter, NoLanesNothingDrivableAndBadConfigsThrow) {
  const DrivableArea empty({}, 2.0, 0.5);
  EXPECT_FALSE(empty.Contains({0.0, 0.0}));
  EXPECT_THROW(DrivableArea(Lanes(), 2.0, 0.0), std::invalid_argument);
  EXPECT_THROW(DrivableArea(Lanes(), -1.0, 0.5), std::invalid_argument);
  // A map spanning 1000 km at 1 mm cells would need 10^18 cells.
  EXPECT_THROW(DrivableArea({{{{0.0, 0.0}, {1e6, 1e6}}, 3.5}}, 2.0, 0.001), std::invalid_argument);
}

}  // namespace
}  // namespace jointsim::perception

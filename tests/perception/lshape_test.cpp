// L-shape fitting (perception/lshape.h, Zhang et al. 2017) and the convex hull it runs on.

#include "perception/lshape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/pose2.h"
#include "perception/convex_hull.h"
#include "synthetic_scene.h"

namespace jointsim::perception {
namespace {

constexpr double kDeg = core::kPi / 180.0;

// A box's orientation error, period pi (a rectangle's heading is known up to a half turn).
double YawErrorDeg(double a, double b) {
  double d = std::fmod(std::abs(a - b), core::kPi);
  return std::min(d, core::kPi - d) / kDeg;
}

Points3f Lift(const std::vector<Eigen::Vector2d>& xy) {
  Points3f out;
  for (const Eigen::Vector2d& p : xy) {
    out.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.8f);
  }
  return out;
}

std::vector<int32_t> Iota(size_t n) {
  std::vector<int32_t> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<int32_t>(i);
  return out;
}

TEST(ConvexHull, SquareWithInteriorAndCollinearPoints) {
  Points2d points = {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}, {0.5, 1.5}, {0, 1}, {2, 2}};
  Points2d hull;
  ConvexHull(points, hull);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], Eigen::Vector2d(0, 0));  // counter-clockwise from the lowest-leftmost
  EXPECT_EQ(hull[1], Eigen::Vector2d(2, 0));
  EXPECT_EQ(hull[2], Eigen::Vector2d(2, 2));
  EXPECT_EQ(hull[3], Eigen::Vector2d(0, 2));
}

void CheckHeadingsAndCentres(const LShapeConfig& config, const char* name) {
  // A 4.6 m x 1.9 m box at 5-25 m in several directions, headings 0-90 deg in 5 deg steps;
  // the two faces that meet at the corner nearest the sensor sampled every 5 cm, 2 cm noise.
  double worst_yaw = 0.0, worst_centre = 0.0;
  int cases = 0;
  for (const double range : {5.0, 12.0, 25.0}) {
    for (const double bearing : {0.3, 2.0, -1.0}) {
      for (int deg = 0; deg <= 90; deg += 5) {
        core::OrientedBox truth;
        truth.centre = range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
        truth.yaw_rad = deg * kDeg;
        truth.length_m = 4.6;
        truth.width_m = 1.9;
        const auto xy =
            test::SampleLShapeEdges(truth, 0.05, 0.02, static_cast<uint64_t>(deg + 1000 * range));
        const Points3f points = Lift(xy);
        const std::vector<int32_t> idx = Iota(points.size());
        LShapeWorkspace ws;
        const BoxFit fit = FitLShape(points, idx.data(), static_cast<int>(idx.size()), config, ws);
        const double yaw_err = YawErrorDeg(fit.observed.yaw_rad, truth.yaw_rad);
        const double centre_err = (fit.observed.centre - truth.centre).norm();
        EXPECT_LT(yaw_err, 1.0) << name << " range " << range << " bearing " << bearing << " deg "
                                << deg;
        EXPECT_LT(centre_err, 0.10)
            << name << " range " << range << " bearing " << bearing << " deg " << deg;
        EXPECT_NEAR(fit.observed.length_m, 4.6, 0.15);  // extremes of noisy points
        EXPECT_NEAR(fit.observed.width_m, 1.9, 0.15);
        worst_yaw = std::max(worst_yaw, yaw_err);
        worst_centre = std::max(worst_centre, centre_err);
        ++cases;
      }
    }
  }
  std::printf("%s: %d cases, worst heading error %.3f deg, worst centre error %.3f m\n", name,
              cases, worst_yaw, worst_centre);
}

TEST(LShape, VarianceCriterionOnHullRecoversHeadingAndCentre) {
  CheckHeadingsAndCentres(LShapeConfig{}, "variance/hull");
}

TEST(LShape, VarianceCriterionOnAllPoints) {
  LShapeConfig config;
  config.use_convex_hull = false;
  CheckHeadingsAndCentres(config, "variance/all points");
}

TEST(LShape, ClosenessCriterion) {
  LShapeConfig config;
  config.criterion = LShapeCriterion::kCloseness;
  CheckHeadingsAndCentres(config, "closeness/hull");
}

TEST(LShape, RearFaceOnlyIsCompletedAwayFromTheSensorKeepingTheSeenCorner) {
  // The lead car 12 m ahead, seen from straight behind: one 1.9 m face.
  core::OrientedBox truth;
  truth.centre = {12.0 + 2.3, 0.2};
  truth.yaw_rad = 0.0;
  truth.length_m = 4.6;
  truth.width_m = 1.9;
  const auto xy = test::SampleVisibleEdges(truth, 0.05, 0.02, 5);
  const Points3f points = Lift(xy);
  const std::vector<int32_t> idx = Iota(points.size());
  LShapeWorkspace ws;
  const BoxFit fit =
      FitLShape(points, idx.data(), static_cast<int>(idx.size()), LShapeConfig{}, ws);
  EXPECT_LT(YawErrorDeg(fit.box.yaw_rad, 0.0), 1.0);  // the length axis runs away from us
  EXPECT_NEAR(fit.box.width_m, 1.9, 0.05);
  EXPECT_NEAR(fit.box.length_m, LShapeConfig{}.min_length_m, 1e-9);
  // Rear edge at x = 12 stays where it was seen; the box extends forward.
  const auto corners = fit.box.Corners();
  double x_min = 1e9;
  for (const auto& c : corners) x_min = std::min(x_min, c.x());
  EXPECT_NEAR(x_min, 12.0, 0.05);
  EXPECT_NEAR(fit.box.centre.x(), 12.0 + 0.5 * LShapeConfig{}.min_length_m, 0.05);
  EXPECT_NEAR(fit.box.centre.y(), 0.2, 0.05);
}

TEST(LShape, ShortSideViewIsCompletedAwayFromTheSensor) {
  // A car's side seen at 8 m to the left (one face, 4.6 m long): width grows away (to +y).
  core::OrientedBox truth;
  truth.centre = {3.0, 8.0 + 0.95};
  truth.yaw_rad = 0.0;
  truth.length_m = 4.6;
  truth.width_m = 1.9;
  // Only the near side: sample it by hand.
  std::vector<Eigen::Vector2d> xy;
  for (int i = 0; i <= 92; ++i) xy.emplace_back(0.7 + 0.05 * i, 8.0 + 0.01 * ((i * 7) % 3 - 1));
  const Points3f points = Lift(xy);
  const std::vector<int32_t> idx = Iota(points.size());
  LShapeWorkspace ws;
  const BoxFit fit =
      FitLShape(points, idx.data(), static_cast<int>(idx.size()), LShapeConfig{}, ws);
  // The side's length is seen (4.6 m) but shorter than the completion length (a side may be
  // partly hidden): the box grows to min_length_m away from the corner nearest the sensor, at
  // x = 0.7 m.
  const LShapeConfig config;
  EXPECT_LT(YawErrorDeg(fit.box.yaw_rad, 0.0), 1.0);
  EXPECT_NEAR(fit.observed.length_m, 4.6, 0.05);
  EXPECT_NEAR(fit.box.length_m, std::max(4.6, config.min_length_m), 0.05);
  EXPECT_NEAR(fit.box.width_m, config.min_width_m, 1e-9);
  EXPECT_NEAR(fit.box.centre.y(), 8.0 + 0.5 * config.min_width_m, 0.03);
  EXPECT_NEAR(fit.box.centre.x(), 0.7 + 0.5 * fit.box.length_m, 0.05);
}

// Points on chosen faces of `box` (edges between its corners: 0 right side, 1 front, 2 left
// side, 3 rear), each face from the end nearer the sensor at the origin for `fraction` of its
// length, every 5 cm with 2 cm noise normal to the face: what one sensor sees of a vehicle
// when other faces are hidden or grazed.
std::vector<Eigen::Vector2d> SampleFaces(const core::OrientedBox& box, std::vector<int> faces,
                                         double fraction, uint64_t seed) {
  const core::CounterRng rng(seed, core::RandomPurpose::kLidarNoise, 97);
  uint64_t c = 0;
  const auto corners = box.Corners();
  std::vector<Eigen::Vector2d> out;
  for (const int e : faces) {
    Eigen::Vector2d a = corners[static_cast<size_t>(e)];
    Eigen::Vector2d b = corners[static_cast<size_t>((e + 1) % 4)];
    if (b.squaredNorm() < a.squaredNorm()) std::swap(a, b);
    const Eigen::Vector2d outward = (0.5 * (a + b) - box.centre).normalized();
    const int n = std::max(2, static_cast<int>(fraction * (b - a).norm() / 0.05));
    for (int i = 0; i <= n; ++i) {
      out.push_back(a + fraction * (b - a) * (static_cast<double>(i) / n) +
                    0.02 * rng.Normal(c++) * outward);
    }
  }
  return out;
}

// The faces of `box` that face the sensor at the origin: its sides and its ends.
struct VisibleFaces {
  int side = -1;
  int end = -1;
};
VisibleFaces FacesTowardsSensor(const core::OrientedBox& box) {
  VisibleFaces v;
  const auto corners = box.Corners();
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d mid =
        0.5 * (corners[static_cast<size_t>(e)] + corners[static_cast<size_t>((e + 1) % 4)]);
    if ((mid - box.centre).dot(-mid) <= 0.0) continue;
    (e % 2 == 0 ? v.side : v.end) = e;
  }
  return v;
}

TEST(LShape, PartialViewsOfACarHaveItsHeading) {
  // A 4.5 m x 1.8 m car at 6-20 m, at headings all round, seen as an L (side and end), as its
  // side only (an I), as its end only, or as its end with a metre of side (a short L). Ends are
  // seen alone only when the sensor looks along the car (within 30 deg of its axis), the short
  // L within 40 deg. The box (length axis, period pi) must be within 1 deg of the heading and
  // its corner nearest the sensor within 10 cm of the car's. An end alone is a 1.8 m line of 37
  // points with 2 cm noise, whose least-squares direction has a 0.37 deg standard deviation:
  // there every case is held to 1.5 deg and the mean to 0.4 deg.
  const LShapeConfig config;
  int cases = 0, ends = 0;
  double worst_yaw = 0.0, worst_corner = 0.0, end_sum = 0.0;
  for (const double range : {6.0, 12.0, 20.0}) {
    for (const double bearing : {0.0, 0.8, 2.4, -1.9}) {
      for (int deg = 0; deg < 360; deg += 10) {
        core::OrientedBox truth;
        truth.centre = range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
        truth.yaw_rad = deg * kDeg;
        truth.length_m = 4.5;
        truth.width_m = 1.8;
        const VisibleFaces faces = FacesTowardsSensor(truth);
        // Angle between the car's axis and the line of sight to its visible end, [0, 90] deg.
        double view_deg = 90.0;
        if (faces.end >= 0) {
          const auto corners = truth.Corners();
          const Eigen::Vector2d mid = 0.5 * (corners[static_cast<size_t>(faces.end)] +
                                             corners[static_cast<size_t>((faces.end + 1) % 4)]);
          view_deg = YawErrorDeg(truth.yaw_rad, std::atan2(mid.y(), mid.x()));
        }
        struct View {
          const char* name;
          std::vector<int> faces;
          double fraction;
          std::vector<int> partial;  // faces seen for one metre only
        };
        std::vector<View> views;
        if (faces.side >= 0 && faces.end >= 0)
          views.push_back({"L", {faces.side, faces.end}, 1.0, {}});
        if (faces.side >= 0) views.push_back({"side", {faces.side}, 1.0, {}});
        if (faces.end >= 0 && view_deg <= 30.0) views.push_back({"end", {faces.end}, 1.0, {}});
        if (faces.end >= 0 && faces.side >= 0 && view_deg <= 40.0) {
          views.push_back({"short L", {faces.end}, 1.0, {faces.side}});
        }
        for (const View& view : views) {
          std::vector<Eigen::Vector2d> xy =
              SampleFaces(truth, view.faces, view.fraction, static_cast<uint64_t>(cases));
          for (const Eigen::Vector2d& p :
               SampleFaces(truth, view.partial, 1.0 / 4.5, static_cast<uint64_t>(cases) + 7)) {
            xy.push_back(p);
          }
          const Points3f points = Lift(xy);
          const std::vector<int32_t> idx = Iota(points.size());
          LShapeWorkspace ws;
          const BoxFit fit =
              FitLShape(points, idx.data(), static_cast<int>(idx.size()), config, ws);
          const double yaw_err = YawErrorDeg(fit.box.yaw_rad, truth.yaw_rad);
          double corner_err = 1e9;
          for (const Eigen::Vector2d& c : truth.Corners()) {
            corner_err = std::min(corner_err, (c - fit.seen_corner).norm());
          }
          const std::string where = std::string(view.name) + " range " + std::to_string(range) +
                                    " bearing " + std::to_string(bearing) + " heading " +
                                    std::to_string(deg);
          const bool end_only = std::string(view.name) == "end";
          EXPECT_LT(yaw_err, end_only ? 1.5 : 1.0) << where;
          EXPECT_LT(corner_err, 0.10) << where;
          if (end_only) {
            end_sum += yaw_err;
            ++ends;
          }
          if (std::string(view.name) != "side") {  // the box grows away from the sensor
            EXPECT_LT((fit.box.centre - truth.centre).norm(),
                      0.5 * std::abs(truth.length_m - config.min_length_m) + 0.1)
                << where;
          }
          worst_yaw = std::max(worst_yaw, yaw_err);
          worst_corner = std::max(worst_corner, corner_err);
          ++cases;
        }
      }
    }
  }
  std::printf(
      "partial views: %d cases, worst heading error %.3f deg, worst corner error %.3f m; ends "
      "alone: %d, mean heading error %.3f deg\n",
      cases, worst_yaw, worst_corner, ends, end_sum / ends);
  EXPECT_GT(cases, 900);
  EXPECT_GT(ends, 50);
  EXPECT_LT(end_sum / ends, 0.4);
}

TEST(LShape, AnchorKeepsTheCornerAndGrowsInward) {
  core::OrientedBox seen;
  seen.centre = {10.0, 5.0};
  seen.yaw_rad = 0.3;
  seen.length_m = 2.0;
  seen.width_m = 1.0;
  const Eigen::Vector2d corner = seen.Corners()[core::OrientedBox::kRearRight];
  const core::OrientedBox grown =
      AnchorBoxAtCorner(seen, corner, 4.5, 1.8, Eigen::Vector2d::Zero());
  EXPECT_NEAR((grown.Corners()[core::OrientedBox::kRearRight] - corner).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(grown.length_m, 4.5);
  EXPECT_DOUBLE_EQ(grown.width_m, 1.8);
  EXPECT_DOUBLE_EQ(grown.yaw_rad, 0.3);
}

}  // namespace
}  // namespace jointsim::perception

// OpenDRIVE reference lines and lane borders against closed forms, and the parser's errors.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/town/opendrive/lane_geometry.h"
#include "sim/town/opendrive/odr_parse.h"
#include "sim/town/opendrive/reference_line.h"

namespace jointsim::sim::opendrive {
namespace {

Geometry Record(GeometryKind kind, double x, double y, double hdg, double length) {
  Geometry g;
  g.kind = kind;
  g.x = x;
  g.y = y;
  g.hdg_rad = hdg;
  g.length_m = length;
  return g;
}

TEST(OpenDriveGeometryTest, ArcEndPointAndHeadingMatchTheCircle) {
  constexpr double kTol = 1e-9;
  Geometry g = Record(GeometryKind::kArc, 12.0, -3.0, 0.4, 60.0);
  g.curvature = -1.0 / 35.0;  // a right turn
  const double r = 1.0 / g.curvature;
  const Eigen::Vector2d centre(g.x - r * std::sin(g.hdg_rad), g.y + r * std::cos(g.hdg_rad));
  const double h1 = g.hdg_rad + g.length_m * g.curvature;
  const RefPoint end = EvaluateGeometry(g, g.length_m);
  EXPECT_NEAR(end.p.x(), centre.x() + r * std::sin(h1), kTol);
  EXPECT_NEAR(end.p.y(), centre.y() - r * std::cos(h1), kTol);
  EXPECT_NEAR(end.hdg_rad, h1, kTol);
  EXPECT_NEAR((end.p - centre).norm(), std::abs(r), kTol);
}

/// x(L), y(L) of the clothoid with heading a u^2 from the origin: the Fresnel power series,
/// summed in long double until the terms vanish.
std::pair<double, double> FresnelReference(double a, double L) {
  long double x = 0, y = 0, fact = 1;  // fact = m!
  for (int m = 0; m < 40; ++m) {
    if (m > 0) fact *= m;
    const long double term = std::pow(static_cast<long double>(a), m) *
                             std::pow(static_cast<long double>(L), 2 * m + 1) /
                             (fact * (2 * m + 1));
    const int sign = (m / 2) % 2 == 0 ? 1 : -1;
    if (m % 2 == 0)
      x += sign * term;
    else
      y += sign * term;
  }
  return {static_cast<double>(x), static_cast<double>(y)};
}

TEST(OpenDriveGeometryTest, ClothoidMatchesTheFresnelSeriesToAMillimetre) {
  // Curvature 0 to 1/50 over 100 m: heading u^2 / (2 * 50 * 100).
  Geometry g = Record(GeometryKind::kSpiral, 0.0, 0.0, 0.0, 100.0);
  g.curv_start = 0.0;
  g.curv_end = 1.0 / 50.0;
  const double a = 0.5 * (g.curv_end - g.curv_start) / g.length_m;
  for (const double ds : {25.0, 50.0, 100.0}) {
    const auto [x, y] = FresnelReference(a, ds);
    const RefPoint p = EvaluateGeometry(g, ds);
    EXPECT_NEAR(p.p.x(), x, 1e-3) << ds;
    EXPECT_NEAR(p.p.y(), y, 1e-3) << ds;
    EXPECT_NEAR(p.p.x(), x, 1e-9) << "far better than the 1 mm asked";
    EXPECT_NEAR(p.p.y(), y, 1e-9);
    EXPECT_NEAR(p.hdg_rad, a * ds * ds, 1e-12);
  }
  const RefPoint end = EvaluateGeometry(g, 100.0);
  EXPECT_NEAR(end.hdg_rad, 1.0, 1e-12);  // k L / 2
}

TEST(OpenDriveGeometryTest, ParamPoly3InBothRangesGivesTheSameCurve) {
  // u(p) = p, v(p) = 0.01 p^2 - 1e-4 p^3 over p in [0, 40] (arcLength) and the same curve
  // written for p in [0, 1] (normalized): coefficients scaled by 40^k.
  constexpr double kTol = 1e-9;
  constexpr double kL = 40.0;
  Geometry arc = Record(GeometryKind::kParamPoly3, 5.0, 7.0, 0.3, kL);
  arc.u_poly = {0.0, 0.0, 1.0, 0.0, 0.0};
  arc.v_poly = {0.0, 0.0, 0.0, 0.01, -1e-4};
  Geometry norm = arc;
  norm.normalized = true;
  norm.u_poly = {0.0, 0.0, kL, 0.0, 0.0};
  norm.v_poly = {0.0, 0.0, 0.0, 0.01 * kL * kL, -1e-4 * kL * kL * kL};
  for (const double ds : {0.0, 13.0, 40.0}) {
    const double u = ds, v = 0.01 * ds * ds - 1e-4 * ds * ds * ds;
    const double c = std::cos(0.3), s = std::sin(0.3);
    const Eigen::Vector2d expected(5.0 + c * u - s * v, 7.0 + s * u + c * v);
    const double heading = 0.3 + std::atan2(0.02 * ds - 3e-4 * ds * ds, 1.0);
    for (const Geometry* g : {&arc, &norm}) {
      const RefPoint p = EvaluateGeometry(*g, ds);
      EXPECT_NEAR(p.p.x(), expected.x(), kTol);
      EXPECT_NEAR(p.p.y(), expected.y(), kTol);
      EXPECT_NEAR(p.hdg_rad, heading, kTol);
    }
  }
}

TEST(OpenDriveGeometryTest, Poly3ReachesTheArcLengthAlongItsCurve) {
  // v(u) = 0.02 u^2: at arc length ds the point lies on the parabola and the parabola's own
  // arc length from 0 to its u is ds (closed form of integral sqrt(1 + (0.04 u)^2)).
  Geometry g = Record(GeometryKind::kPoly3, 0.0, 0.0, 0.0, 30.0);
  g.poly3 = {0.0, 0.0, 0.0, 0.02, 0.0};
  const RefPoint p = EvaluateGeometry(g, 30.0);
  const double u = p.p.x(), k = 0.04;
  const double length = 0.5 * u * std::sqrt(1 + k * k * u * u) + std::asinh(k * u) / (2.0 * k);
  EXPECT_NEAR(length, 30.0, 1e-9);
  EXPECT_NEAR(p.p.y(), 0.02 * u * u, 1e-9);
  EXPECT_NEAR(p.hdg_rad, std::atan(k * u), 1e-9);
}

constexpr const char* kTwoLaneRoad = R"(<?xml version="1.0"?>
<OpenDRIVE>
  <road id="9" length="100" junction="-1">
    <planView>
      <geometry s="0" x="0" y="0" hdg="0" length="100"><line/></geometry>
    </planView>
    <lanes>
      <laneOffset s="0" a="0.5" b="0.01" c="0" d="0"/>
      <laneSection s="0">
        <left>
          <lane id="1" type="driving"><width sOffset="0" a="3.5" b="0" c="0" d="0"/></lane>
        </left>
        <center><lane id="0" type="none"/></center>
        <right>
          <lane id="-1" type="driving"><width sOffset="0" a="3.0" b="0" c="0" d="0"/></lane>
          <lane id="-2" type="sidewalk">
            <width sOffset="0" a="2.0" b="0.1" c="0" d="0"/>
            <width sOffset="20" a="4.0" b="0" c="-0.0001" d="0"/>
          </lane>
        </right>
      </laneSection>
    </lanes>
  </road>
</OpenDRIVE>
)";

TEST(OpenDriveGeometryTest, LaneBordersAddWidthsOutwardFromTheLaneOffset) {
  constexpr double kTol = 1e-12;
  const Map map = ParseOpenDriveText(kTwoLaneRoad, "inline.xodr");
  ASSERT_EQ(map.roads.size(), 1u);
  for (const double s : {10.0, 50.0}) {
    const double t0 = 0.5 + 0.01 * s;
    const double w2 = s < 20.0 ? 2.0 + 0.1 * s : 4.0 - 0.0001 * (s - 20.0) * (s - 20.0);
    const std::vector<LaneSpan> spans = LaneSpansAt(map.roads[0], 0, s);
    ASSERT_EQ(spans.size(), 3u);
    EXPECT_EQ(spans[0].id, -1);
    EXPECT_NEAR(spans[0].inner_t_m, t0, kTol);
    EXPECT_NEAR(spans[0].outer_t_m, t0 - 3.0, kTol);
    EXPECT_EQ(spans[1].id, -2);
    EXPECT_NEAR(spans[1].outer_t_m, t0 - 3.0 - w2, kTol);
    EXPECT_EQ(spans[2].id, 1);
    EXPECT_NEAR(spans[2].outer_t_m, t0 + 3.5, kTol);
  }
}

TEST(OpenDriveGeometryTest, SamplingKeepsChordsWithinTwoCentimetresAndStepsWithinAMetre) {
  std::string text = kTwoLaneRoad;
  text.replace(text.find("<line/>"), 7, R"(<arc curvature="0.125"/>)");  // radius 8 m
  const Map map = ParseOpenDriveText(text, "inline.xodr");
  const SectionSamples st = SampleSection(map.roads[0], 0, SamplingConfig{});
  double worst = 0.0;
  for (size_t j = 0; j + 1 < st.s.size(); ++j) {
    EXPECT_LE(st.s[j + 1] - st.s[j], 1.0 + 1e-9);
    // Distance of the mid-station point of the outermost border from the chord.
    const double mid = 0.5 * (st.s[j] + st.s[j + 1]);
    const auto point = [&](double s) {
      return OffsetPoint(ReferencePoint(map.roads[0], s),
                         LaneSpansAt(map.roads[0], 0, s)[1].outer_t_m);
    };
    const Eigen::Vector2d a = point(st.s[j]), b = point(st.s[j + 1]), m = point(mid);
    const Eigen::Vector2d ab = (b - a).normalized();
    worst = std::max(worst, std::abs(ab.x() * (m - a).y() - ab.y() * (m - a).x()));
  }
  EXPECT_LE(worst, 0.02);
  EXPECT_GT(worst, 0.005) << "the border of radius ~14 m at 1 m steps bends ~1 cm per chord";
}

TEST(OpenDriveGeometryTest, BorderRecordsPlaceTheOuterBorderFromLaneZero) {
  std::string text = kTwoLaneRoad;
  const std::string width = R"(<width sOffset="0" a="3.5" b="0" c="0" d="0"/>)";
  text.replace(text.find(width), width.size(),
               R"(<border sOffset="0" a="3.0" b="0.02" c="0" d="0"/>)");
  const Map map = ParseOpenDriveText(text, "border.xodr");
  const std::vector<LaneSpan> spans = LaneSpansAt(map.roads[0], 0, 40.0);
  const double t0 = 0.5 + 0.01 * 40.0;
  EXPECT_EQ(spans[2].id, 1);
  EXPECT_NEAR(spans[2].inner_t_m, t0, 1e-12);
  EXPECT_NEAR(spans[2].outer_t_m, t0 + 3.0 + 0.02 * 40.0, 1e-12);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseOpenDriveText(text, "bad.xodr");
  } catch (const MapError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OpenDriveParseTest, ErrorsNameTheFileAndLine) {
  std::string text = kTwoLaneRoad;
  EXPECT_EQ(ErrorOf(std::string(text).replace(text.find("<line/>"), 7, "<clothoid/>")),
            "bad.xodr:5: road 9: unsupported geometry <clothoid> (supported: line, arc, spiral, "
            "poly3, paramPoly3)");
  EXPECT_EQ(ErrorOf(std::string(text).replace(text.find("a=\"3.0\""), 7, "a=\"-0.5\"")),
            "bad.xodr:15: road 9 lane -1: negative width -0.5 m at s = 0");
  EXPECT_EQ(ErrorOf(std::string(text).replace(text.find("</left>"), 7, "</lefts>")),
            "bad.xodr:12: malformed XML: Start-end tags mismatch");
  EXPECT_EQ(ErrorOf(std::string(text).replace(text.find("length=\"100\""), 12, "length=\"0\"")),
            "bad.xodr:3: road 9 has zero length");
  EXPECT_EQ(ErrorOf(std::string(text).replace(text.find("<planView>"), 10,
                                              "<link><predecessor elementType=\"road\" "
                                              "elementId=\"4\" contactPoint=\"end\"/></link>"
                                              "<planView>")),
            "bad.xodr:4: road 9 links to road 4, which does not exist");
}

TEST(OpenDriveParseTest, ZeroWidthLaneIsOneWarning) {
  std::string text = kTwoLaneRoad;
  text.replace(text.find("a=\"3.5\""), 7, "a=\"0\"");
  const Map map = ParseOpenDriveText(text, "odd.xodr");
  ASSERT_EQ(map.warnings.size(), 1u);
  EXPECT_EQ(map.warnings[0],
            "odd.xodr:11: road 9 lane 1: zero width all along its section (ignored)");
}

TEST(OpenDriveParseTest, SpeedUnitsBecomeMetresPerSecond) {
  std::string text = kTwoLaneRoad;
  text.replace(text.find("<planView>"), 10,
               R"(<type s="0" type="town"><speed max="25" unit="mph"/></type><planView>)");
  text.replace(text.find("</lane>"), 7, R"(<speed sOffset="0" max="36" unit="km/h"/></lane>)");
  const Map map = ParseOpenDriveText(text, "speed.xodr");
  ASSERT_EQ(map.roads[0].speed.size(), 1u);
  EXPECT_NEAR(map.roads[0].speed[0].a, 25 * 0.44704, 1e-12);
  EXPECT_NEAR(map.roads[0].sections[0].Find(1)->speeds.at(0).a, 10.0, 1e-12);
}

}  // namespace
}  // namespace jointsim::sim::opendrive

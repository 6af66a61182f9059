#include "sim/town/geometry.h"

#include <algorithm>
#include <cmath>

#include "core/polyline.h"
#include "core/pose2.h"

namespace jointsim::sim::town_detail {
namespace {

using Eigen::Vector2d;

Vector2d RightOf(const Vector2d& t) { return {t.y(), -t.x()}; }
Vector2d LeftOf(const Vector2d& t) { return {-t.y(), t.x()}; }

constexpr double kPoleSpacingM = 35.0;
constexpr double kPoleOffsetM = 1.0;  ///< from the curb into the sidewalk

/// Straight roads become one piece; curved ones one piece per sample interval.
std::vector<size_t> PieceBreaks(const std::vector<Vector2d>& tangents) {
  const bool straight = std::all_of(tangents.begin(), tangents.end(), [&](const Vector2d& t) {
    return (t - tangents.front()).norm() < 1e-9;
  });
  if (straight) return {0, tangents.size() - 1};
  std::vector<size_t> breaks;
  for (size_t i = 0; i < tangents.size(); ++i) breaks.push_back(i);
  return breaks;
}

void AddRoadStrip(const std::vector<Vector2d>& p, const std::vector<Vector2d>& t, double half_width,
                  MeshSet* meshes) {
  const std::vector<size_t> breaks = PieceBreaks(t);
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    const size_t a = breaks[k], b = breaks[k + 1];
    AddFlatPolygon({p[a] + half_width * RightOf(t[a]), p[b] + half_width * RightOf(t[b]),
                    p[b] - half_width * RightOf(t[b]), p[a] - half_width * RightOf(t[a])},
                   kRoadSurfaceZM, &(*meshes)[SemanticClass::kRoad]);
    for (const double side : {1.0, -1.0}) {  // sidewalk slabs; their sides are the curbs
      const Vector2d na = side * RightOf(t[a]), nb = side * RightOf(t[b]);
      const double w0 = half_width, w1 = half_width + kSidewalkWidthM;
      AddPolygonPrism({p[a] + w0 * na, p[a] + w1 * na, p[b] + w1 * nb, p[b] + w0 * nb}, 0.0,
                      kSidewalkHeightM, &(*meshes)[SemanticClass::kSidewalk]);
    }
  }
}

void AddPolesAlong(const std::vector<Vector2d>& p, double half_width, DecorRng* rng,
                   MeshSet* meshes, Town* town) {
  const core::Polyline centre(p);
  const double length = centre.length();
  const int count = static_cast<int>(std::floor((length - 12.0) / kPoleSpacingM)) + 1;
  if (count < 1) return;
  const double first = 0.5 * (length - (count - 1) * kPoleSpacingM);  // centred on the road
  for (int k = 0; k < count; ++k) {
    const double s = first + k * kPoleSpacingM;
    const double h = centre.HeadingAt(s);
    const Vector2d right(std::sin(h), -std::cos(h));
    // Alternate sides so each side has a pole every 2 x spacing.
    const double side = (k % 2 == 0) ? 1.0 : -1.0;
    AddPole(centre.PointAt(s) + side * (half_width + kPoleOffsetM) * right, rng->Uniform(4.0, 6.0),
            meshes, town);
  }
}

/// Where the lines a + s u and b + t v meet (they are not parallel here).
Vector2d Intersect(const Vector2d& a, const Vector2d& u, const Vector2d& b, const Vector2d& v) {
  const double denom = u.x() * v.y() - u.y() * v.x();
  const double s = ((b - a).x() * v.y() - (b - a).y() * v.x()) / denom;
  return a + s * u;
}

struct ArmEnd {
  double bearing = 0.0;
  Vector2d point, out;  ///< cut-back centre point; unit direction away from the junction
  double half_width = 0.0;
};

/// The sidewalk between two arms adjacent counter-clockwise: one quad for gaps up to a straight
/// angle, two quads around the outer corner for wider gaps (a corner's outside).
void AddCornerSidewalk(const ArmEnd& a, const ArmEnd& b, MeshSet* meshes) {
  TriangleMesh* mesh = &(*meshes)[SemanticClass::kSidewalk];
  const Vector2d pa = LeftOf(a.out), pb = RightOf(b.out);
  const double wa0 = a.half_width, wa1 = a.half_width + kSidewalkWidthM;
  const double wb0 = b.half_width, wb1 = b.half_width + kSidewalkWidthM;
  double gap = b.bearing - a.bearing;
  if (gap <= 0.0) gap += 2.0 * core::kPi;
  if (gap < core::kPi + 1e-6) {
    AddPolygonPrism(
        {a.point + wa0 * pa, a.point + wa1 * pa, b.point + wb1 * pb, b.point + wb0 * pb}, 0.0,
        kSidewalkHeightM, mesh);
    return;
  }
  const Vector2d inner = Intersect(a.point + wa0 * pa, a.out, b.point + wb0 * pb, b.out);
  const Vector2d outer = Intersect(a.point + wa1 * pa, a.out, b.point + wb1 * pb, b.out);
  AddPolygonPrism({a.point + wa0 * pa, a.point + wa1 * pa, outer, inner}, 0.0, kSidewalkHeightM,
                  mesh);
  AddPolygonPrism({inner, outer, b.point + wb1 * pb, b.point + wb0 * pb}, 0.0, kSidewalkHeightM,
                  mesh);
}

void AddJunctionGeometry(const NetworkSpec& spec, const std::vector<double>& radius, size_t node,
                         MeshSet* meshes) {
  const Vector2d centre = spec.nodes[node].position;
  std::vector<ArmEnd> arms;
  for (const RoadSpec& road : spec.roads) {
    for (const bool at_start : {true, false}) {
      if ((at_start ? road.start_node : road.end_node) != static_cast<int>(node)) continue;
      ArmEnd arm;
      arm.out = (road.centre.back() - road.centre.front()).normalized() * (at_start ? 1.0 : -1.0);
      arm.point = centre + radius[node] * arm.out;
      arm.bearing = std::atan2(arm.out.y(), arm.out.x());
      arm.half_width = road.HalfWidth();
      arms.push_back(arm);
    }
  }
  std::sort(arms.begin(), arms.end(),
            [](const ArmEnd& a, const ArmEnd& b) { return a.bearing < b.bearing; });
  // Junction area: hull of every arm's end edge and of its width square at the centre, which
  // fills the outside of corners where left turns sweep wide. Behind the centre the square is
  // only as deep as the narrowest arm, so it stops at the curb of a T junction's through road.
  double narrowest = INFINITY;
  for (const ArmEnd& arm : arms) narrowest = std::min(narrowest, arm.half_width);
  std::vector<Vector2d> corners;
  for (const ArmEnd& arm : arms) {
    const Vector2d across = arm.half_width * LeftOf(arm.out);
    for (const double side : {1.0, -1.0}) {
      corners.push_back(arm.point + side * across);
      corners.push_back(centre + side * across + arm.half_width * arm.out);
      corners.push_back(centre + side * across - narrowest * arm.out);
    }
  }
  AddFlatPolygon(ConvexHull(corners), kRoadSurfaceZM, &(*meshes)[SemanticClass::kRoad]);
  for (size_t k = 0; k < arms.size(); ++k)
    AddCornerSidewalk(arms[k], arms[(k + 1) % arms.size()], meshes);
}

}  // namespace

void AddBoxObstacle(SemanticClass semantic, const Vector2d& centre, double yaw_rad,
                    double half_length_m, double half_width_m, double height_m, MeshSet* meshes,
                    Town* town) {
  AddBox(centre, yaw_rad, half_length_m, half_width_m, 0.0, height_m, &(*meshes)[semantic]);
  Footprint f;
  f.shape = Footprint::Shape::kBox;
  f.semantic = semantic;
  f.centre = centre;
  f.yaw_rad = yaw_rad;
  f.half_length_m = half_length_m;
  f.half_width_m = half_width_m;
  town->footprints.push_back(f);
}

// A round static obstacle (pole, trunk) for Box2D.
void AddCircleFootprint(const Vector2d& centre, double radius_m, SemanticClass semantic,
                        Town* town) {
  Footprint f;
  f.shape = Footprint::Shape::kCircle;
  f.semantic = semantic;
  f.centre = centre;
  f.radius_m = radius_m;
  town->footprints.push_back(f);
}

void AddPole(const Vector2d& centre, double height_m, MeshSet* meshes, Town* town) {
  constexpr double kRadiusM = 0.12;
  AddPrism(centre, kRadiusM, 8, 0.0, height_m, &(*meshes)[SemanticClass::kPole]);
  AddCircleFootprint(centre, kRadiusM, SemanticClass::kPole, town);
}

void AddTree(const Vector2d& centre, DecorRng* rng, MeshSet* meshes, Town* town) {
  constexpr double kTrunkRadiusM = 0.2;
  const double trunk_top = rng->Uniform(2.0, 3.0);
  const double crown_radius = rng->Uniform(1.5, 2.5);
  const double crown_top = trunk_top + rng->Uniform(3.0, 5.0);
  TriangleMesh* mesh = &(*meshes)[SemanticClass::kVegetation];
  AddPrism(centre, kTrunkRadiusM, 6, 0.0, trunk_top + 0.5, mesh);  // reaches into the crown
  AddCrown(centre, crown_radius, trunk_top, crown_top, mesh);
  AddCircleFootprint(centre, kTrunkRadiusM, SemanticClass::kVegetation, town);
}

void AddRoadGeometry(const NetworkSpec& spec, DecorRng* rng, MeshSet* meshes, Town* town) {
  const std::vector<double> radius = NodeRadii(spec);
  for (const RoadSpec& road : spec.roads) {
    std::vector<Vector2d> points, tangents;
    CutBackCentre(spec, road, radius, &points, &tangents);
    AddRoadStrip(points, tangents, road.HalfWidth(), meshes);
    AddPolesAlong(points, road.HalfWidth(), rng, meshes, town);
  }
  for (size_t n = 0; n < spec.nodes.size(); ++n) {
    if (spec.nodes[n].is_junction) AddJunctionGeometry(spec, radius, n, meshes);
  }
}

}  // namespace jointsim::sim::town_detail

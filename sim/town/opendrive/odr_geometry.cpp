// Static geometry of an OpenDRIVE town: lane surfaces from the sampled lane borders (elevation
// applied), sidewalks as slabs whose sides are the curbs, junction and turnaround areas; then
// decorations (poles, fenced house plots, trees) outside the outermost lanes, each placed only
// where it touches no lane, sidewalk or earlier decoration.

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/pose2.h"
#include "sim/town/opendrive/odr_build.h"
#include "sim/town/road_network.h"

namespace jointsim::sim::opendrive {
namespace {

using Eigen::Vector2d;
using town_detail::MeshSet;

constexpr double kSidewalkHeightM = town_detail::kSidewalkHeightM;
constexpr double kRoadLiftM = 0.01;       ///< lanes just above the ground
constexpr double kJunctionLiftM = 0.008;  ///< junction pads just under the lanes crossing them

Vector2d Unit(double hdg) { return {std::cos(hdg), std::sin(hdg)}; }

bool Collinear(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const Vector2d u = b - a, v = d - c;
  const double nu = u.norm(), nv = v.norm();
  if (nu < 1e-9 || nv < 1e-9) return nu < 1e-9 && nv < 1e-9;
  return std::abs(u.x() * v.y() - u.y() * v.x()) / (nu * nv) < 1e-7 && u.dot(v) > 0.0;
}

/// One lane's strip over a section: quads between consecutive stations, straight runs of
/// constant width merged into one quad.
void AddStrip(const SectionSamples& st, size_t lane, LaneType type, MeshSet* meshes) {
  const size_t n = st.s.size();
  const auto inner = [&](size_t j) { return OffsetPoint(st.ref[j], st.spans[j][lane].inner_t_m); };
  const auto outer = [&](size_t j) { return OffsetPoint(st.ref[j], st.spans[j][lane].outer_t_m); };
  size_t a = 0;
  while (a + 1 < n) {
    size_t b = a + 1;
    while (b + 1 < n && std::abs(st.z_m[b + 1] - st.z_m[a]) < 1e-4 &&
           Collinear(inner(a), inner(a + 1), inner(b), inner(b + 1)) &&
           Collinear(outer(a), outer(a + 1), outer(b), outer(b + 1))) {
      ++b;
    }
    const std::vector<Vector2d> quad = {inner(a), outer(a), outer(b), inner(b)};
    const bool empty = (quad[0] - quad[1]).norm() < 0.01 && (quad[2] - quad[3]).norm() < 0.01;
    const double z = 0.5 * (st.z_m[a] + st.z_m[b]);
    if (!empty) {
      if (type == LaneType::kSidewalk) {
        town_detail::AddPolygonPrism(town_detail::ConvexHull(quad), z, z + kSidewalkHeightM,
                                     &(*meshes)[SemanticClass::kSidewalk]);
      } else if (type == LaneType::kBorder) {
        town_detail::AddFlatPolygon(quad, z + 0.5 * kRoadLiftM, &(*meshes)[SemanticClass::kGround]);
      } else {
        town_detail::AddFlatPolygon(quad, z + kRoadLiftM, &(*meshes)[SemanticClass::kRoad]);
      }
    }
    a = b;
  }
}

/// Points of a lane's two borders (centre +- half width) between two arc lengths, for hulls.
void AddBorderPoints(const Lane& lane, double from_s_m, double to_s_m, std::vector<Vector2d>* out) {
  const core::Polyline& c = lane.centre;
  for (size_t i = 0; i < c.points().size(); ++i) {
    if (c.arc_lengths()[i] < from_s_m - 1e-9 || c.arc_lengths()[i] > to_s_m + 1e-9) continue;
    const double h = c.HeadingAt(c.arc_lengths()[i], 0.0);
    const Vector2d left(-std::sin(h), std::cos(h));
    const double half = 0.5 * lane.width_m;
    out->push_back(c.points()[i] + half * left);
    out->push_back(c.points()[i] - half * left);
  }
}

/// Discs that must stay clear, on a grid of 4 m cells.
class Occupancy {
 public:
  void Add(const Vector2d& c, double radius_m) {
    const auto [i0, j0] = Cell(c - Vector2d::Constant(radius_m));
    const auto [i1, j1] = Cell(c + Vector2d::Constant(radius_m));
    for (int64_t i = i0; i <= i1; ++i) {
      for (int64_t j = j0; j <= j1; ++j) cells_[Key(i, j)].push_back({c, radius_m});
    }
  }
  bool Free(const Vector2d& p, double margin_m) const {
    const auto [i, j] = Cell(p);
    const auto it = cells_.find(Key(i, j));
    if (it == cells_.end()) return true;
    for (const auto& [c, r] : it->second) {
      if ((p - c).squaredNorm() < (r + margin_m) * (r + margin_m)) return false;
    }
    return true;
  }
  /// A box (centre, yaw, half sizes) clear by margin_m: its outline every metre and centre.
  bool BoxFree(const Vector2d& centre, double yaw, double hl, double hw, double margin_m) const {
    const Vector2d u = Unit(yaw), v(-u.y(), u.x());
    if (!Free(centre, margin_m)) return false;
    const int nl = std::max(1, static_cast<int>(std::ceil(2.0 * hl))),
              nw = std::max(1, static_cast<int>(std::ceil(2.0 * hw)));
    for (int a = 0; a <= nl; ++a) {
      for (int c = 0; c <= nw; ++c) {
        if (a != 0 && a != nl && c != 0 && c != nw && (a + c) % 2 == 1) continue;
        const Vector2d p = centre + (-hl + 2.0 * hl * a / nl) * u + (-hw + 2.0 * hw * c / nw) * v;
        if (!Free(p, margin_m)) return false;
      }
    }
    return true;
  }

 private:
  static constexpr double kCellM = 4.0;
  static std::pair<int64_t, int64_t> Cell(const Vector2d& p) {
    return {static_cast<int64_t>(std::floor(p.x() / kCellM)),
            static_cast<int64_t>(std::floor(p.y() / kCellM))};
  }
  static int64_t Key(int64_t i, int64_t j) { return i * 1000003LL + j; }
  std::unordered_map<int64_t, std::vector<std::pair<Vector2d, double>>> cells_;
};

/// A road side's outer edge: the outer border of its outermost lane, with outward normals.
struct Edge {
  std::vector<Vector2d> points, outward;
  std::vector<double> arc;
  bool sidewalk = false;  ///< the outermost lane is a sidewalk at least 1.5 m wide
  Vector2d NormalAt(double u) const {
    const size_t i = std::clamp<size_t>(
        static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), u) - arc.begin()), 1,
        arc.size() - 1);
    return outward[i];
  }
  Vector2d PointAt(double u) const {
    const size_t i = std::clamp<size_t>(
        static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), u) - arc.begin()), 1,
        arc.size() - 1);
    const double f = std::clamp((u - arc[i - 1]) / std::max(1e-9, arc[i] - arc[i - 1]), 0.0, 1.0);
    return points[i - 1] + f * (points[i] - points[i - 1]);
  }
  double length() const { return arc.empty() ? 0.0 : arc.back(); }
};

Edge EdgeOf(const Road& road, const std::vector<SectionSamples>& samples, bool right) {
  Edge edge;
  const double sign = right ? -1.0 : 1.0;
  for (const SectionSamples& st : samples) {
    for (size_t j = 0; j < st.s.size(); ++j) {
      double outer = PiecewiseAt(road.lane_offset, st.s[j]);
      bool sidewalk = false;
      for (const LaneSpan& span : st.spans[j]) {
        if ((span.id < 0) != right || span.type == LaneType::kNone || span.width_m() < 1e-3)
          continue;
        if (sign * span.outer_t_m >= sign * outer) {
          outer = span.outer_t_m;
          sidewalk = span.type == LaneType::kSidewalk && span.width_m() >= 1.5;
        }
      }
      edge.sidewalk = edge.sidewalk || sidewalk;
      const Vector2d p = OffsetPoint(st.ref[j], outer);
      if (!edge.points.empty() && (p - edge.points.back()).norm() < 1e-3) continue;
      edge.arc.push_back(edge.points.empty() ? 0.0
                                             : edge.arc.back() + (p - edge.points.back()).norm());
      edge.points.push_back(p);
      const Vector2d left(-std::sin(st.ref[j].hdg_rad), std::cos(st.ref[j].hdg_rad));
      edge.outward.push_back(sign * left);
    }
  }
  return edge;
}

void DecorateEdge(const Edge& edge, bool right, const Occupancy& carriageway, Occupancy* all,
                  town_detail::DecorRng* rng, MeshSet* meshes, Town* town) {
  constexpr double kPlotM = 16.0, kPoleSpacingM = 70.0, kFenceOffsetM = 1.0;
  const double length = edge.length();
  if (length < 4.0) return;
  // Poles: on the sidewalk 1 m from the curb, or 1 m off the edge; alternate sides.
  for (double u = right ? 17.5 : 52.5; u < length - 2.0; u += kPoleSpacingM) {
    const Vector2d n = edge.NormalAt(u);
    const Vector2d p = edge.PointAt(u) + (edge.sidewalk ? -1.0 : 1.0) * n;
    if (!carriageway.Free(p, 0.6)) continue;
    town_detail::AddPole(p, rng->Uniform(4.0, 6.0), meshes, town);
    all->Add(p, 0.3);
  }
  for (double u0 = 2.0; u0 + kPlotM <= length - 2.0; u0 += kPlotM) {
    const double um = u0 + 0.5 * kPlotM;
    const Vector2d n = edge.NormalAt(um);
    const double yaw = std::atan2(n.y(), n.x()) + 0.5 * core::kPi;  // along the road
    // Front fence with a 3 m gate.
    for (const auto& [a, b] : {std::pair{u0, um - 1.5}, std::pair{um + 1.5, u0 + kPlotM}}) {
      const Vector2d pa = edge.PointAt(a) + kFenceOffsetM * n,
                     pb = edge.PointAt(b) + kFenceOffsetM * n;
      const Vector2d c = 0.5 * (pa + pb);
      const double hl = 0.5 * (pb - pa).norm();
      const double fyaw = std::atan2((pb - pa).y(), (pb - pa).x());
      if (hl < 0.5 || !all->BoxFree(c, fyaw, hl, 0.05, 0.4)) continue;
      town_detail::AddBoxObstacle(SemanticClass::kFence, c, fyaw, hl, 0.05, 1.2, meshes, town);
      for (double f = -hl; f <= hl; f += 1.0) all->Add(c + f * Unit(fyaw), 0.1);
    }
    const double hl = rng->Uniform(4.0, 5.5), hw = rng->Uniform(3.5, 4.5);
    const double ridge = rng->Uniform(6.0, 10.0), eaves = ridge - rng->Uniform(2.0, 3.0);
    const Vector2d house = edge.PointAt(um) + (kFenceOffsetM + 5.0 + hw) * n;
    if (all->BoxFree(house, yaw, hl, hw, 0.8)) {
      town_detail::AddHouse(house, yaw, hl, hw, eaves, ridge, &(*meshes)[SemanticClass::kBuilding]);
      Footprint f;
      f.semantic = SemanticClass::kBuilding;
      f.centre = house;
      f.yaw_rad = yaw;
      f.half_length_m = hl;
      f.half_width_m = hw;
      town->footprints.push_back(f);
      all->Add(house, std::hypot(hl, hw));
    }
    const Vector2d tree = edge.PointAt(u0) + (kFenceOffsetM + rng->Uniform(3.0, 14.0)) * n;
    if (rng->Uniform(0.0, 1.0) < 0.6 && all->Free(tree, 2.8)) {
      town_detail::AddTree(tree, rng, meshes, town);
      all->Add(tree, 2.5);
    }
  }
}

}  // namespace

void AddOdrRoadGeometry(const OdrBuild& build, MeshSet* meshes) {
  const Map& map = *build.map;
  for (size_t r = 0; r < map.roads.size(); ++r) {
    for (const SectionSamples& st : build.samples[r]) {
      for (size_t i = 0; i < st.spans.front().size(); ++i) {
        const LaneType type = st.spans.front()[i].type;
        if (type != LaneType::kNone) AddStrip(st, i, type, meshes);
      }
    }
  }
  // Junction pads: the hull of the connectors' borders fills the space between the lanes.
  const Town& town = *build.town;
  for (const Junction& junction : town.junctions) {
    std::vector<Vector2d> points;
    double z_sum = 0.0;
    int z_count = 0;
    for (int c : junction.connectors) {
      for (const Piece& p : build.pieces) {  // the pad at the mean height of its roads
        if (!p.alive || p.town_lane != c) continue;
        const std::vector<double>& zs = build.samples[p.road][p.section].z_m;
        if (p.turnaround_junction >= 0) {
          // The bulb beyond the road end, at the end's height (the run-outs lie on the road).
          AddBorderPoints(town.lane(c), kTurnaroundRunOutM,
                          town.lane(c).centre.length() - kTurnaroundRunOutM, &points);
          z_sum += p.travels_along_s() ? zs.back() : zs.front();
          ++z_count;
          continue;
        }
        AddBorderPoints(town.lane(c), 0.0, town.lane(c).centre.length(), &points);
        for (const double z : zs) {
          z_sum += z;
          ++z_count;
        }
      }
    }
    if (points.size() < 3) continue;
    const double z = z_count > 0 ? z_sum / z_count : 0.0;
    town_detail::AddFlatPolygon(town_detail::ConvexHull(points), z + kJunctionLiftM,
                                &(*meshes)[SemanticClass::kRoad]);
  }
}

void AddOdrDecorations(const OdrBuild& build, town_detail::DecorRng* rng, MeshSet* meshes,
                       Town* town) {
  const Map& map = *build.map;
  Occupancy carriageway, all;
  for (size_t r = 0; r < map.roads.size(); ++r) {
    for (const SectionSamples& st : build.samples[r]) {
      for (size_t j = 0; j < st.s.size(); ++j) {
        const double step = j + 1 < st.s.size() ? st.s[j + 1] - st.s[j] : 0.0;
        for (const LaneSpan& span : st.spans[j]) {
          if (span.type == LaneType::kNone || span.width_m() < 1e-3) continue;
          const Vector2d c = OffsetPoint(st.ref[j], span.centre_t_m());
          const double radius = 0.5 * span.width_m() + 0.5 * step + 0.05;
          all.Add(c, radius);
          if (span.type != LaneType::kSidewalk) carriageway.Add(c, radius);
        }
      }
    }
  }
  for (const Lane& lane : town->lanes) {  // connectors and turnarounds too
    for (const Vector2d& p : lane.centre.points()) {
      all.Add(p, 0.5 * lane.width_m + 0.6);
      carriageway.Add(p, 0.5 * lane.width_m + 0.6);
    }
  }
  for (size_t r = 0; r < map.roads.size(); ++r) {
    if (map.roads[r].in_junction()) continue;
    for (const bool right : {true, false}) {
      DecorateEdge(EdgeOf(map.roads[r], build.samples[r], right), right, carriageway, &all, rng,
                   meshes, town);
    }
  }
}

}  // namespace jointsim::sim::opendrive

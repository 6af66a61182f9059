#pragma once
// Private to sim/town: an OpenDRIVE (ASAM, .xodr) map as read from its XML, before sampling.
// Plain records in the file's own terms (s, t, lane ids); each keeps the line it came from so
// errors found later can still say FILE:LINE.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace jointsim::sim::opendrive {

/// a + b ds + c ds^2 + d ds^3 with ds = s - s0 (width, laneOffset, elevation, poly3 records).
struct Cubic {
  double s0 = 0.0;
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
  double At(double s) const {
    const double ds = s - s0;
    return a + ds * (b + ds * (c + ds * d));
  }
  double SlopeAt(double s) const {
    const double ds = s - s0;
    return b + ds * (2.0 * c + 3.0 * d * ds);
  }
};

/// The record of a piecewise cubic in force at s: the last whose s0 <= s (the first before any).
double PiecewiseAt(const std::vector<Cubic>& records, double s);

enum class GeometryKind { kLine, kArc, kSpiral, kPoly3, kParamPoly3 };

/// One `<geometry>` of a road's planView: a piece of the reference line from (x, y, hdg) at s.
struct Geometry {
  GeometryKind kind = GeometryKind::kLine;
  double s = 0.0, x = 0.0, y = 0.0, hdg_rad = 0.0, length_m = 0.0;
  double curvature = 0.0;                   ///< arc, 1/m
  double curv_start = 0.0, curv_end = 0.0;  ///< spiral, 1/m, linear in s
  Cubic poly3;                              ///< poly3: v(u) in the local frame (s0 = 0)
  Cubic u_poly, v_poly;                     ///< paramPoly3: u(p), v(p) (s0 = 0)
  bool normalized = false;                  ///< paramPoly3 pRange: p in [0, 1], else [0, length]
  int line = 0;
};

enum class LaneType { kNone, kDriving, kSidewalk, kShoulder, kBorder, kParking, kOther };

struct LaneRecord {
  int id = 0;  ///< left positive, right negative, centre 0
  LaneType type = LaneType::kNone;
  std::vector<Cubic> widths;     ///< s0 = sOffset from the section start
  std::vector<int> width_lines;  ///< the line of each width record
  std::vector<Cubic> borders;    ///< outer border's distance from lane 0, used when no width
  std::optional<int> predecessor, successor;
  std::vector<Cubic> speeds;  ///< a = limit in m/s, s0 = sOffset
  int line = 0;
};

struct LaneSection {
  double s = 0.0;
  std::vector<LaneRecord> lanes;  ///< as in the file; the centre lane included
  int line = 0;
  const LaneRecord* Find(int id) const {
    for (const LaneRecord& lane : lanes) {
      if (lane.id == id) return &lane;
    }
    return nullptr;
  }
};

/// A road's `<predecessor>` or `<successor>`.
struct RoadLink {
  bool to_junction = false;
  std::string element_id;
  bool contact_start = true;  ///< roads: contactPoint="start" (else "end")
  int line = 0;
};

struct Signal {
  std::string id;
  double s = 0.0, t = 0.0;
  bool dynamic = false;
  std::string type;
  std::string orientation;
  int line = 0;
};

struct Road {
  std::string id;
  double length_m = 0.0;
  std::string junction = "-1";  ///< the junction it belongs to (connecting road), or "-1"
  std::optional<RoadLink> predecessor, successor;
  std::vector<Geometry> geometries;
  std::vector<Cubic> elevation;
  std::vector<Cubic> lane_offset;
  std::vector<Cubic> speed;  ///< road <type><speed>: a = limit in m/s, s0 = the type's s
  std::vector<LaneSection> sections;
  std::vector<Signal> signals;
  int line = 0;
  bool in_junction() const { return junction != "-1"; }
  /// End of section k along s (the next section's start, or the road's length).
  double SectionEnd(size_t k) const {
    return k + 1 < sections.size() ? sections[k + 1].s : length_m;
  }
};

struct LaneLink {
  int from = 0, to = 0;
};

struct Connection {
  std::string incoming_road;
  std::string connecting_road;  ///< or, in a direct junction, the linkedRoad
  bool contact_start = true;
  std::vector<LaneLink> lane_links;
  int line = 0;
};

struct JunctionRecord {
  std::string id;
  std::vector<Connection> connections;
  std::vector<std::string> controllers;  ///< in the junction's order (by sequence when given)
  int line = 0;
};

struct Controller {
  std::string id;
  int sequence = 0;
  std::vector<std::string> signal_ids;
  int line = 0;
};

struct Map {
  std::string file;  ///< as opened, for messages
  std::vector<Road> roads;
  std::vector<JunctionRecord> junctions;
  std::vector<Controller> controllers;
  std::vector<std::string> warnings;  ///< recoverable oddities, one line each (FILE:LINE: what)

  std::map<std::string, int> road_by_id;      ///< index into roads
  std::map<std::string, int> junction_by_id;  ///< index into junctions

  int RoadIndex(const std::string& id) const {  ///< -1 if absent
    const auto it = road_by_id.find(id);
    return it == road_by_id.end() ? -1 : it->second;
  }
  int JunctionIndex(const std::string& id) const {  ///< -1 if absent
    const auto it = junction_by_id.find(id);
    return it == junction_by_id.end() ? -1 : it->second;
  }
};

}  // namespace jointsim::sim::opendrive

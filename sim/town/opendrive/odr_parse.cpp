#include "sim/town/opendrive/odr_parse.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>

namespace jointsim::sim::opendrive {
namespace {

/// Turns pugixml's byte offsets into 1-based line numbers.
class Lines {
 public:
  explicit Lines(const std::string& text) {
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(static_cast<ptrdiff_t>(i));
    }
  }
  int Of(ptrdiff_t offset) const {
    return static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) -
                            newlines_.begin()) +
           1;
  }

 private:
  std::vector<ptrdiff_t> newlines_;
};

struct Reader {
  const std::string& file;
  const Lines& lines;
  Map* map;

  int LineOf(const pugi::xml_node& node) const { return lines.Of(node.offset_debug()); }
  [[noreturn]] void Fail(int line, const std::string& what) const {
    throw MapError(file + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void Fail(const pugi::xml_node& node, const std::string& what) const {
    Fail(LineOf(node), what);
  }
  void Warn(int line, const std::string& what) const {
    map->warnings.push_back(file + ":" + std::to_string(line) + ": " + what);
  }

  std::string Text(const pugi::xml_node& node, const char* name) const {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a) Fail(node, std::string("<") + node.name() + "> lacks attribute '" + name + "'");
    return a.value();
  }
  std::string Text(const pugi::xml_node& node, const char* name, const char* fallback) const {
    const pugi::xml_attribute a = node.attribute(name);
    return a ? a.value() : fallback;
  }
  double Number(const pugi::xml_node& node, const char* name) const {
    const std::string text = Text(node, name);
    return ParseNumber(node, name, text);
  }
  double Number(const pugi::xml_node& node, const char* name, double fallback) const {
    const pugi::xml_attribute a = node.attribute(name);
    return a ? ParseNumber(node, name, a.value()) : fallback;
  }
  int Integer(const pugi::xml_node& node, const char* name) const {
    const double x = Number(node, name);
    if (x != std::floor(x) || std::abs(x) > 1e9) {
      Fail(node, std::string("attribute '") + name + "' must be an integer, not '" +
                     Text(node, name) + "'");
    }
    return static_cast<int>(x);
  }
  double ParseNumber(const pugi::xml_node& node, const char* name, const std::string& text) const {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(begin, &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(x)) {
      Fail(node, std::string("<") + node.name() + "> attribute '" + name + "' is not a number: '" +
                     text + "'");
    }
    return x;
  }
  Cubic ReadCubic(const pugi::xml_node& node, const char* s_name) const {
    return {Number(node, s_name), Number(node, "a"), Number(node, "b"), Number(node, "c"),
            Number(node, "d")};
  }
};

/// A speed record in m/s (unit "m/s" when absent, as the standard says).
double SpeedMps(const Reader& r, const pugi::xml_node& node) {
  const double max = r.Number(node, "max");
  const std::string unit = r.Text(node, "unit", "m/s");
  double mps = max;
  if (unit == "mph") {
    mps = max * 0.44704;
  } else if (unit == "km/h") {
    mps = max / 3.6;
  } else if (unit != "m/s") {
    r.Fail(node, "speed unit '" + unit + "' is not one of m/s, mph, km/h");
  }
  if (!(mps > 0.0)) r.Fail(node, "speed max must be > 0, not '" + r.Text(node, "max") + "'");
  return mps;
}

Geometry ReadGeometry(const Reader& r, const pugi::xml_node& node, const std::string& road_id) {
  Geometry g;
  g.line = r.LineOf(node);
  g.s = r.Number(node, "s");
  g.x = r.Number(node, "x");
  g.y = r.Number(node, "y");
  g.hdg_rad = r.Number(node, "hdg");
  g.length_m = r.Number(node, "length");
  if (g.length_m < 0.0) r.Fail(node, "road " + road_id + ": geometry of negative length");
  const pugi::xml_node shape = node.first_child();
  const std::string kind = shape ? shape.name() : "";
  if (kind == "line") {
    g.kind = GeometryKind::kLine;
  } else if (kind == "arc") {
    g.kind = GeometryKind::kArc;
    g.curvature = r.Number(shape, "curvature");
  } else if (kind == "spiral") {
    g.kind = GeometryKind::kSpiral;
    g.curv_start = r.Number(shape, "curvStart");
    g.curv_end = r.Number(shape, "curvEnd");
  } else if (kind == "poly3") {
    g.kind = GeometryKind::kPoly3;
    g.poly3 = {0.0, r.Number(shape, "a"), r.Number(shape, "b"), r.Number(shape, "c"),
               r.Number(shape, "d")};
  } else if (kind == "paramPoly3") {
    g.kind = GeometryKind::kParamPoly3;
    g.u_poly = {0.0, r.Number(shape, "aU"), r.Number(shape, "bU"), r.Number(shape, "cU"),
                r.Number(shape, "dU")};
    g.v_poly = {0.0, r.Number(shape, "aV"), r.Number(shape, "bV"), r.Number(shape, "cV"),
                r.Number(shape, "dV")};
    const std::string range = r.Text(shape, "pRange", "normalized");
    if (range != "normalized" && range != "arcLength") {
      r.Fail(shape, "paramPoly3 pRange '" + range + "' is not arcLength or normalized");
    }
    g.normalized = range == "normalized";
  } else {
    r.Fail(shape ? shape : node, "road " + road_id + ": unsupported geometry <" + kind +
                                     "> (supported: line, arc, spiral, poly3, paramPoly3)");
  }
  return g;
}

LaneType LaneTypeOf(const std::string& type) {
  if (type == "driving" || type == "entry" || type == "exit" || type == "onRamp" ||
      type == "offRamp" || type == "connectingRamp") {
    return LaneType::kDriving;
  }
  if (type == "sidewalk" || type == "walking") return LaneType::kSidewalk;
  if (type == "shoulder") return LaneType::kShoulder;
  if (type == "border") return LaneType::kBorder;
  if (type == "parking") return LaneType::kParking;
  if (type == "none") return LaneType::kNone;
  return LaneType::kOther;
}

LaneRecord ReadLane(const Reader& r, const pugi::xml_node& node) {
  LaneRecord lane;
  lane.line = r.LineOf(node);
  lane.id = r.Integer(node, "id");
  lane.type = LaneTypeOf(r.Text(node, "type", "none"));
  for (const pugi::xml_node& w : node.children("width")) {
    lane.widths.push_back(r.ReadCubic(w, "sOffset"));
    lane.width_lines.push_back(r.LineOf(w));
  }
  for (const pugi::xml_node& b : node.children("border")) {
    lane.borders.push_back(r.ReadCubic(b, "sOffset"));
  }
  if (const pugi::xml_node link = node.child("link")) {
    if (const pugi::xml_node p = link.child("predecessor")) lane.predecessor = r.Integer(p, "id");
    if (const pugi::xml_node s = link.child("successor")) lane.successor = r.Integer(s, "id");
  }
  for (const pugi::xml_node& sp : node.children("speed")) {
    lane.speeds.push_back({r.Number(sp, "sOffset", 0.0), SpeedMps(r, sp), 0.0, 0.0, 0.0});
  }
  return lane;
}

/// Negative widths are errors; a lane that is zero wide all along its section is a warning.
void CheckWidths(const Reader& r, const Road& road, size_t k, const LaneRecord& lane) {
  if (lane.id == 0 || lane.type == LaneType::kNone || !lane.borders.empty()) return;
  const double section_length = road.SectionEnd(k) - road.sections[k].s;
  double widest = 0.0;
  for (size_t i = 0; i < lane.widths.size(); ++i) {
    const double from = lane.widths[i].s0;
    const double to = i + 1 < lane.widths.size() ? lane.widths[i + 1].s0 : section_length;
    for (int j = 0; j <= 8; ++j) {
      const double ds = from + (std::max(to, from) - from) * j / 8.0;
      const double w = lane.widths[i].At(ds);
      if (w < -1e-6) {
        std::ostringstream what;
        what << "road " << road.id << " lane " << lane.id << ": negative width " << w
             << " m at s = " << road.sections[k].s + ds;
        r.Fail(lane.width_lines[i], what.str());
      }
      widest = std::max(widest, w);
    }
  }
  if (widest <= 1e-6) {
    r.Warn(lane.line, "road " + road.id + " lane " + std::to_string(lane.id) +
                          ": zero width all along its section (ignored)");
  }
}

void ReadLanes(const Reader& r, const pugi::xml_node& lanes, Road* road) {
  for (const pugi::xml_node& o : lanes.children("laneOffset")) {
    road->lane_offset.push_back(r.ReadCubic(o, "s"));
  }
  for (const pugi::xml_node& sec : lanes.children("laneSection")) {
    LaneSection section;
    section.line = r.LineOf(sec);
    section.s = r.Number(sec, "s");
    for (const char* side : {"left", "center", "right"}) {
      for (const pugi::xml_node& lane : sec.child(side).children("lane")) {
        section.lanes.push_back(ReadLane(r, lane));
      }
    }
    if (!road->sections.empty() && section.s < road->sections.back().s) {
      r.Fail(sec, "road " + road->id + ": lane sections out of order (s decreases)");
    }
    road->sections.push_back(std::move(section));
  }
  if (road->sections.empty()) r.Fail(r.LineOf(lanes), "road " + road->id + " has no laneSection");
  for (size_t k = 0; k < road->sections.size(); ++k) {
    for (const LaneRecord& lane : road->sections[k].lanes) CheckWidths(r, *road, k, lane);
  }
}

std::optional<RoadLink> ReadLink(const Reader& r, const pugi::xml_node& node) {
  if (!node) return std::nullopt;
  RoadLink link;
  link.line = r.LineOf(node);
  const std::string type = r.Text(node, "elementType");
  if (type != "road" && type != "junction") {
    r.Fail(node, "link elementType '" + type + "' is not road or junction");
  }
  link.to_junction = type == "junction";
  link.element_id = r.Text(node, "elementId");
  if (!link.to_junction) {
    const std::string contact = r.Text(node, "contactPoint", "start");
    if (contact != "start" && contact != "end") {
      r.Fail(node, "contactPoint '" + contact + "' is not start or end");
    }
    link.contact_start = contact == "start";
  }
  return link;
}

Road ReadRoad(const Reader& r, const pugi::xml_node& node) {
  Road road;
  road.line = r.LineOf(node);
  road.id = r.Text(node, "id");
  road.length_m = r.Number(node, "length");
  road.junction = r.Text(node, "junction", "-1");
  if (!(road.length_m > 1e-6)) r.Fail(node, "road " + road.id + " has zero length");
  if (const pugi::xml_node link = node.child("link")) {
    road.predecessor = ReadLink(r, link.child("predecessor"));
    road.successor = ReadLink(r, link.child("successor"));
  }
  for (const pugi::xml_node& type : node.children("type")) {
    if (const pugi::xml_node speed = type.child("speed")) {
      road.speed.push_back({r.Number(type, "s"), SpeedMps(r, speed), 0.0, 0.0, 0.0});
    }
  }
  for (const pugi::xml_node& g : node.child("planView").children("geometry")) {
    road.geometries.push_back(ReadGeometry(r, g, road.id));
  }
  if (road.geometries.empty()) r.Fail(node, "road " + road.id + " has no planView geometry");
  for (size_t i = 1; i < road.geometries.size(); ++i) {
    if (road.geometries[i].s < road.geometries[i - 1].s) {
      r.Fail(road.geometries[i].line,
             "road " + road.id + ": geometries out of order (s decreases)");
    }
  }
  for (const pugi::xml_node& e : node.child("elevationProfile").children("elevation")) {
    road.elevation.push_back(r.ReadCubic(e, "s"));
  }
  const pugi::xml_node lanes = node.child("lanes");
  if (!lanes) r.Fail(node, "road " + road.id + " has no <lanes>");
  ReadLanes(r, lanes, &road);
  for (const pugi::xml_node& s : node.child("signals").children("signal")) {
    Signal signal;
    signal.line = r.LineOf(s);
    signal.id = r.Text(s, "id");
    signal.s = r.Number(s, "s");
    signal.t = r.Number(s, "t", 0.0);
    signal.dynamic = r.Text(s, "dynamic", "no") == "yes";
    signal.type = r.Text(s, "type", "");
    signal.orientation = r.Text(s, "orientation", "none");
    road.signals.push_back(signal);
  }
  return road;
}

JunctionRecord ReadJunction(const Reader& r, const pugi::xml_node& node) {
  JunctionRecord junction;
  junction.line = r.LineOf(node);
  junction.id = r.Text(node, "id");
  for (const pugi::xml_node& c : node.children("connection")) {
    Connection connection;
    connection.line = r.LineOf(c);
    connection.incoming_road = r.Text(c, "incomingRoad");
    // A direct junction (OpenDRIVE 1.7) links the incoming road's lanes straight to a
    // linkedRoad's, without a connecting road.
    connection.connecting_road =
        c.attribute("connectingRoad") ? r.Text(c, "connectingRoad") : r.Text(c, "linkedRoad");
    const std::string contact = r.Text(c, "contactPoint", "start");
    if (contact != "start" && contact != "end") {
      r.Fail(c, "contactPoint '" + contact + "' is not start or end");
    }
    connection.contact_start = contact == "start";
    for (const pugi::xml_node& l : c.children("laneLink")) {
      connection.lane_links.push_back({r.Integer(l, "from"), r.Integer(l, "to")});
    }
    junction.connections.push_back(std::move(connection));
  }
  std::vector<std::pair<double, std::string>> controllers;
  for (const pugi::xml_node& c : node.children("controller")) {
    controllers.emplace_back(r.Number(c, "sequence", static_cast<double>(controllers.size())),
                             r.Text(c, "id"));
  }
  std::stable_sort(controllers.begin(), controllers.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& c : controllers) junction.controllers.push_back(std::move(c.second));
  return junction;
}

void CheckLinks(const Reader& r) {
  const Map& map = *r.map;
  for (const Road& road : map.roads) {
    for (const auto& link : {road.predecessor, road.successor}) {
      if (!link) continue;
      const bool found = link->to_junction ? map.JunctionIndex(link->element_id) >= 0
                                           : map.RoadIndex(link->element_id) >= 0;
      if (!found) {
        r.Fail(link->line, "road " + road.id + " links to " +
                               (link->to_junction ? "junction " : "road ") + link->element_id +
                               ", which does not exist");
      }
    }
    if (road.in_junction() && map.JunctionIndex(road.junction) < 0) {
      r.Fail(road.line, "road " + road.id + " belongs to junction " + road.junction +
                            ", which does not exist");
    }
  }
  for (const JunctionRecord& junction : map.junctions) {
    for (const Connection& c : junction.connections) {
      for (const std::string& id : {c.incoming_road, c.connecting_road}) {
        if (map.RoadIndex(id) < 0) {
          r.Fail(c.line, "junction " + junction.id + " connection names road " + id +
                             ", which does not exist");
        }
      }
    }
  }
}

}  // namespace

double PiecewiseAt(const std::vector<Cubic>& records, double s) {
  if (records.empty()) return 0.0;
  size_t i = 0;
  while (i + 1 < records.size() && records[i + 1].s0 <= s) ++i;
  return records[i].At(s);
}

Map ParseOpenDriveText(const std::string& text, const std::string& file) {
  const Lines lines(text);
  Map map;
  map.file = file;
  const Reader r{file, lines, &map};
  pugi::xml_document doc;
  const pugi::xml_parse_result result = doc.load_buffer(text.data(), text.size());
  if (!result)
    r.Fail(lines.Of(result.offset), std::string("malformed XML: ") + result.description());
  const pugi::xml_node root = doc.child("OpenDRIVE");
  if (!root) r.Fail(1, "not an OpenDRIVE file (no <OpenDRIVE> root element)");
  for (const pugi::xml_node& node : root.children("road")) {
    map.roads.push_back(ReadRoad(r, node));
    if (!map.road_by_id.emplace(map.roads.back().id, static_cast<int>(map.roads.size()) - 1)
             .second) {
      r.Fail(node, "road id " + map.roads.back().id + " is used twice");
    }
  }
  if (map.roads.empty()) r.Fail(r.LineOf(root), "the map has no roads");
  for (const pugi::xml_node& node : root.children("junction")) {
    map.junctions.push_back(ReadJunction(r, node));
    if (!map.junction_by_id
             .emplace(map.junctions.back().id, static_cast<int>(map.junctions.size()) - 1)
             .second) {
      r.Fail(node, "junction id " + map.junctions.back().id + " is used twice");
    }
  }
  for (const pugi::xml_node& node : root.children("controller")) {
    Controller controller;
    controller.line = r.LineOf(node);
    controller.id = r.Text(node, "id");
    controller.sequence = static_cast<int>(r.Number(node, "sequence", 0.0));
    for (const pugi::xml_node& c : node.children("control")) {
      const std::string id = r.Text(c, "signalId");
      if (std::find(controller.signal_ids.begin(), controller.signal_ids.end(), id) ==
          controller.signal_ids.end()) {
        controller.signal_ids.push_back(id);
      }
    }
    map.controllers.push_back(std::move(controller));
  }
  CheckLinks(r);
  return map;
}

Map ParseOpenDrive(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(file, ec)) {
    throw MapError(file.string() + ": cannot open the OpenDRIVE map (no such file)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseOpenDriveText(text.str(), file.string());
}

}  // namespace jointsim::sim::opendrive

// Junction internals: connector curves, their conflicts, and the fixed-time signals.

#include <algorithm>
#include <array>
#include <cmath>

#include "core/pose2.h"
#include "sim/town/road_network.h"

namespace jointsim::sim::town_detail {
namespace {

using Eigen::Vector2d;

Vector2d Bezier(const std::array<Vector2d, 4>& c, double t) {
  const double u = 1.0 - t;
  return u * u * u * c[0] + 3.0 * u * u * t * c[1] + 3.0 * u * t * t * c[2] + t * t * t * c[3];
}

/// Minimum distance between two polylines, measured from the vertices of a to the segments of b
/// and back; vertices are <= 0.6 m apart so this is within a few cm of the true minimum.
double MinDistance(const core::Polyline& a, const core::Polyline& b) {
  double best = INFINITY;
  for (const Vector2d& p : a.points()) best = std::min(best, b.Project(p).distance_m);
  for (const Vector2d& p : b.points()) best = std::min(best, a.Project(p).distance_m);
  return best;
}

bool Conflict(const Lane& a, const Lane& b) {
  constexpr double kConflictDistanceM = 2.0;
  // Connectors from one incoming lane share their start and diverge; they never cross.
  if (a.predecessors == b.predecessors) return false;
  if (a.successors == b.successors) return true;  // merge onto the same lane
  return MinDistance(a.centre, b.centre) < kConflictDistanceM;
}

}  // namespace

std::vector<Vector2d> ConnectorCurve(const Vector2d& p0, const Vector2d& t0, const Vector2d& p1,
                                     const Vector2d& t1) {
  // Control-arm length of the cubic that best approximates a circular arc of the same turn
  // angle theta: (4/3) tan(theta/4) r with r = chord / (2 sin(theta/2)); chord/3 when straight.
  const double chord = (p1 - p0).norm();
  const double theta = std::acos(std::clamp(t0.dot(t1), -1.0, 1.0));
  const double arm =
      theta < 1e-3 ? chord / 3.0
                   : chord * (4.0 / 3.0) * std::tan(theta / 4.0) / (2.0 * std::sin(theta / 2.0));
  const std::array<Vector2d, 4> c = {p0, p0 + arm * t0, p1 - arm * t1, p1};
  double length = 0.0;
  for (int i = 0; i < 64; ++i) length += (Bezier(c, (i + 1) / 64.0) - Bezier(c, i / 64.0)).norm();
  const int pieces = std::max(2, static_cast<int>(std::ceil(length / 0.5)));
  std::vector<Vector2d> points;
  for (int i = 0; i <= pieces; ++i) points.push_back(Bezier(c, static_cast<double>(i) / pieces));
  points.front() = p0;  // exact, so the connector meets its road lanes to the bit
  points.back() = p1;
  return points;
}

void ComputeConflicts(Town* town) {
  for (const Junction& junction : town->junctions) {
    const std::vector<int>& ids = junction.connectors;
    for (size_t i = 0; i < ids.size(); ++i) {
      for (size_t j = i + 1; j < ids.size(); ++j) {
        Lane& a = town->lane(ids[i]);
        Lane& b = town->lane(ids[j]);
        if (!Conflict(a, b)) continue;
        a.conflicts.push_back(b.id);
        b.conflicts.push_back(a.id);
      }
    }
  }
  for (Lane& lane : town->lanes) std::sort(lane.conflicts.begin(), lane.conflicts.end());
}

constexpr double kOpposingToleranceRad = 0.5;  // about 30 degrees

void AddTrafficLights(const NetworkSpec& spec, const std::vector<RoadLanes>& road_lanes,
                      Town* town) {
  int junction_id = 0;
  for (size_t n = 0; n < spec.nodes.size(); ++n) {
    if (!spec.nodes[n].is_junction) continue;
    Junction& junction = town->junction(junction_id++);
    if (!spec.signalised[n]) continue;
    // One phase per approach, taken counter-clockwise by the approach's bearing from the centre.
    std::vector<std::pair<double, std::vector<int>>> approaches;
    for (size_t r = 0; r < spec.roads.size(); ++r) {
      const RoadSpec& road = spec.roads[r];
      for (const bool at_start : {false, true}) {
        if ((at_start ? road.start_node : road.end_node) != static_cast<int>(n)) continue;
        const Vector2d far_end = at_start ? road.centre.back() : road.centre.front();
        const Vector2d d = far_end - junction.centre;
        approaches.emplace_back(std::atan2(d.y(), d.x()),
                                at_start ? road_lanes[r].backward : road_lanes[r].forward);
      }
    }
    if (approaches.size() < 3) continue;
    std::sort(approaches.begin(), approaches.end());
    TrafficLight light;
    light.junction_id = junction.id;
    // Opposing approaches (bearings about pi apart) share a phase, as in a two-phase signal;
    // their left turns cross the opposing straight traffic and take turns with it through the
    // traffic module's connector reservation.
    std::vector<char> used(approaches.size(), 0);
    for (size_t i = 0; i < approaches.size(); ++i) {
      if (used[i]) continue;
      used[i] = 1;
      std::vector<int> phase = approaches[i].second;
      for (size_t j = i + 1; j < approaches.size(); ++j) {
        const double apart = std::abs(core::WrapAngle(approaches[j].first - approaches[i].first));
        if (used[j] || apart < core::kPi - kOpposingToleranceRad) continue;
        used[j] = 1;
        phase.insert(phase.end(), approaches[j].second.begin(), approaches[j].second.end());
        break;
      }
      std::sort(phase.begin(), phase.end());
      light.phases.push_back(std::move(phase));
    }
    // Offsets differ per junction so the town's lights do not all switch at once.
    light.offset_s = std::fmod(7.0 * junction.id, light.cycle_s());
    junction.traffic_light = static_cast<int>(town->traffic_lights.size());
    town->traffic_lights.push_back(std::move(light));
  }
}

}  // namespace jointsim::sim::town_detail

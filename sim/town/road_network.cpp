#include "sim/town/road_network.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/pose2.h"

namespace jointsim::sim::town_detail {
namespace {

using Eigen::Vector2d;

Vector2d RightOf(const Vector2d& t) { return {t.y(), -t.x()}; }

/// Junction radius: the widest road plus room for the turning curves and the crossing sidewalk.
double JunctionRadius(const NetworkSpec& spec, int node) {
  double half_width = 0.0;
  for (const RoadSpec& road : spec.roads) {
    if (road.start_node == node || road.end_node == node) {
      half_width = std::max(half_width, road.HalfWidth());
    }
  }
  return half_width + 6.5;
}

/// One end of a road at a node, with the lanes that arrive and leave there.
struct RoadEnd {
  int road = -1;
  bool at_start = false;
  const std::vector<int>* incoming = nullptr;  ///< innermost first
  const std::vector<int>* outgoing = nullptr;  ///< innermost first
  Vector2d arrive_dir = Vector2d::Zero();      ///< driving direction of incoming lanes at the end
};

int AddRoadLane(const std::vector<Vector2d>& points, const std::vector<Vector2d>& tangents,
                double offset_right_m, bool reverse, const RoadSpec& road, int road_id,
                int end_junction, Town* town) {
  std::vector<Vector2d> lane_points;
  for (size_t i = 0; i < points.size(); ++i) {
    lane_points.push_back(points[i] + offset_right_m * RightOf(tangents[i]));
  }
  if (reverse) std::reverse(lane_points.begin(), lane_points.end());
  Lane lane;
  lane.id = static_cast<int>(town->lanes.size());
  lane.kind = LaneKind::kRoad;
  lane.centre = core::Polyline(std::move(lane_points));
  lane.speed_limit_mps = road.speed_limit_mps;
  lane.width_m = kLaneWidthM;
  lane.road_id = road_id;
  lane.junction_id = end_junction;
  town->lanes.push_back(std::move(lane));
  return town->lanes.back().id;
}

TurnKind ClassifyTurn(const Vector2d& arrive_dir, const Vector2d& leave_dir) {
  const double turn = std::atan2(arrive_dir.x() * leave_dir.y() - arrive_dir.y() * leave_dir.x(),
                                 arrive_dir.dot(leave_dir));
  if (std::abs(turn) < 30.0 * core::kPi / 180.0) return TurnKind::kStraight;
  return turn > 0.0 ? TurnKind::kLeft : TurnKind::kRight;
}

void AddConnector(int from, int to, TurnKind turn, int junction_id, Town* town) {
  const Lane& in = town->lane(from);
  const Lane& out = town->lane(to);
  const double in_len = in.centre.length();
  const double in_h = in.centre.HeadingAt(in_len, 0.0);
  const double out_h = out.centre.HeadingAt(0.0, 0.0);
  Lane lane;
  lane.id = static_cast<int>(town->lanes.size());
  lane.kind = LaneKind::kConnector;
  lane.turn = turn;
  lane.centre = core::Polyline(
      ConnectorCurve(in.centre.points().back(), {std::cos(in_h), std::sin(in_h)},
                     out.centre.points().front(), {std::cos(out_h), std::sin(out_h)}));
  lane.speed_limit_mps = std::min(in.speed_limit_mps, out.speed_limit_mps);
  if (turn != TurnKind::kStraight)
    lane.speed_limit_mps = std::min(lane.speed_limit_mps, kTurnSpeedLimitMps);
  lane.junction_id = junction_id;
  lane.successors = {to};
  town->lane(from).successors.push_back(lane.id);
  town->junction(junction_id).connectors.push_back(lane.id);
  town->lanes.push_back(std::move(lane));
}

/// Lane pairs (incoming index, outgoing index; innermost = leftmost = 0) for one movement:
/// the leftmost lane turns left, the rightmost turns right, both go straight on their side.
std::vector<std::pair<size_t, size_t>> LanePairs(TurnKind turn, size_t n_in, size_t n_out) {
  std::vector<std::pair<size_t, size_t>> pairs;
  if (turn == TurnKind::kLeft || turn == TurnKind::kStraight) pairs.emplace_back(0, 0);
  if (turn == TurnKind::kRight || turn == TurnKind::kStraight) {
    const std::pair<size_t, size_t> rightmost{n_in - 1, n_out - 1};
    if (pairs.empty() || pairs.front() != rightmost) pairs.push_back(rightmost);
  }
  return pairs;
}

void ConnectJunction(const std::vector<RoadEnd>& ends, int junction_id, Town* town) {
  for (const RoadEnd& in : ends) {
    for (int lane : *in.incoming) town->junction(junction_id).incoming_lanes.push_back(lane);
    for (const RoadEnd& out : ends) {
      if (&in == &out) continue;  // no U-turns
      const TurnKind turn = ClassifyTurn(in.arrive_dir, -out.arrive_dir);
      for (const auto& [i, o] : LanePairs(turn, in.incoming->size(), out.outgoing->size())) {
        AddConnector((*in.incoming)[i], (*out.outgoing)[o], turn, junction_id, town);
      }
    }
    // A lane whose side has no movement here (a right lane at a left-only corner) would be a
    // dead end; let it take every movement into the matching lane instead.
    for (size_t i = 0; i < in.incoming->size(); ++i) {
      if (!town->lane((*in.incoming)[i]).successors.empty()) continue;
      for (const RoadEnd& out : ends) {
        if (&in == &out) continue;
        const TurnKind turn = ClassifyTurn(in.arrive_dir, -out.arrive_dir);
        const size_t o = std::min(i, out.outgoing->size() - 1);
        AddConnector((*in.incoming)[i], (*out.outgoing)[o], turn, junction_id, town);
      }
    }
  }
}

void ConnectJoint(const std::vector<RoadEnd>& ends, int node, Town* town) {
  if (ends.size() != 2 || ends[0].incoming->size() != ends[1].outgoing->size()) {
    throw std::logic_error("town: joint node " + std::to_string(node) +
                           " needs two road ends with matching lanes");
  }
  for (size_t e = 0; e < 2; ++e) {
    const RoadEnd& in = ends[e];
    const RoadEnd& out = ends[1 - e];
    for (size_t k = 0; k < in.incoming->size(); ++k) {
      town->lane((*in.incoming)[k]).successors.push_back((*out.outgoing)[k]);
    }
  }
}

std::vector<RoadEnd> EndsAt(const NetworkSpec& spec, const std::vector<RoadLanes>& lanes, int node,
                            const Town& town) {
  std::vector<RoadEnd> ends;
  for (size_t r = 0; r < spec.roads.size(); ++r) {
    for (const bool at_start : {false, true}) {
      const RoadSpec& road = spec.roads[r];
      if ((at_start ? road.start_node : road.end_node) != node) continue;
      RoadEnd end;
      end.road = static_cast<int>(r);
      end.at_start = at_start;
      end.incoming = at_start ? &lanes[r].backward : &lanes[r].forward;
      end.outgoing = at_start ? &lanes[r].forward : &lanes[r].backward;
      const Lane& lane = town.lane(end.incoming->front());
      const double h = lane.centre.HeadingAt(lane.centre.length(), 0.0);
      end.arrive_dir = {std::cos(h), std::sin(h)};
      ends.push_back(end);
    }
  }
  return ends;
}

}  // namespace

std::vector<double> NodeRadii(const NetworkSpec& spec) {
  std::vector<double> radius(spec.nodes.size(), 0.0);
  for (size_t n = 0; n < spec.nodes.size(); ++n) {
    if (spec.nodes[n].is_junction) radius[n] = JunctionRadius(spec, static_cast<int>(n));
  }
  return radius;
}

/// The road's centre line between its cut-back points (junction ends are cut back by radius).
void CutBackCentre(const NetworkSpec& spec, const RoadSpec& road, const std::vector<double>& radius,
                   std::vector<Vector2d>* points, std::vector<Vector2d>* tangents) {
  const bool cut_start = spec.nodes[road.start_node].is_junction;
  const bool cut_end = spec.nodes[road.end_node].is_junction;
  if (!cut_start && !cut_end) {
    *points = road.centre;
    *tangents = road.tangents;
    return;
  }
  // Only straight roads reach junctions, so the cut-back line is straight too.
  const Vector2d a = road.centre.front();
  const Vector2d b = road.centre.back();
  const Vector2d t = (b - a).normalized();
  const Vector2d from = cut_start ? Vector2d(a + radius[road.start_node] * t) : a;
  const Vector2d to = cut_end ? Vector2d(b - radius[road.end_node] * t) : b;
  const double length = (to - from).norm();
  if ((to - from).dot(t) <= 1.0) throw std::logic_error("town: road shorter than its junctions");
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / 5.0)));
  points->clear();
  tangents->assign(static_cast<size_t>(pieces) + 1, t);
  for (int i = 0; i <= pieces; ++i) points->push_back(from + (length * i / pieces) * t);
}

RoadSpec StraightRoad(const NetworkSpec& spec, int start_node, int end_node, int lanes_each_way,
                      double speed_limit_mps) {
  RoadSpec road;
  road.start_node = start_node;
  road.end_node = end_node;
  road.lanes_each_way = lanes_each_way;
  road.speed_limit_mps = speed_limit_mps;
  const Vector2d a = spec.nodes[static_cast<size_t>(start_node)].position;
  const Vector2d b = spec.nodes[static_cast<size_t>(end_node)].position;
  road.centre = {a, b};
  road.tangents.assign(2, (b - a).normalized());
  return road;
}

std::vector<RoadLanes> BuildLaneGraph(const NetworkSpec& spec, Town* town) {
  const std::vector<double> radius = NodeRadii(spec);
  std::vector<int> junction_of(spec.nodes.size(), -1);
  for (size_t n = 0; n < spec.nodes.size(); ++n) {
    if (!spec.nodes[n].is_junction) continue;
    Junction junction;
    junction.id = static_cast<int>(town->junctions.size());
    junction.centre = spec.nodes[n].position;
    junction.radius_m = radius[n];
    junction_of[n] = junction.id;
    town->junctions.push_back(junction);
  }
  std::vector<RoadLanes> road_lanes(spec.roads.size());
  for (size_t r = 0; r < spec.roads.size(); ++r) {
    const RoadSpec& road = spec.roads[r];
    std::vector<Vector2d> points, tangents;
    CutBackCentre(spec, road, radius, &points, &tangents);
    for (int k = 0; k < road.lanes_each_way; ++k) {
      const double offset = (k + 0.5) * kLaneWidthM;
      const int id = static_cast<int>(r);
      road_lanes[r].forward.push_back(
          AddRoadLane(points, tangents, offset, false, road, id, junction_of[road.end_node], town));
      road_lanes[r].backward.push_back(AddRoadLane(points, tangents, -offset, true, road, id,
                                                   junction_of[road.start_node], town));
    }
  }
  for (size_t n = 0; n < spec.nodes.size(); ++n) {
    const std::vector<RoadEnd> ends = EndsAt(spec, road_lanes, static_cast<int>(n), *town);
    if (spec.nodes[n].is_junction) {
      ConnectJunction(ends, junction_of[n], town);
    } else {
      ConnectJoint(ends, static_cast<int>(n), town);
    }
  }
  for (const Lane& lane : town->lanes) {
    if (lane.successors.empty()) {
      throw std::logic_error("town: lane " + std::to_string(lane.id) + " is a dead end");
    }
    for (int s : lane.successors) town->lane(s).predecessors.push_back(lane.id);
  }
  return road_lanes;
}

}  // namespace jointsim::sim::town_detail

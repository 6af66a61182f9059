#pragma once
// Private to sim/town: the abstract road network a preset describes (nodes and roads), and the
// function that turns it into the lane graph of a Town (lanes, junctions, connectors, conflicts).

#include <Eigen/Core>
#include <vector>

#include "sim/town/town.h"

namespace jointsim::sim::town_detail {

constexpr double kLaneWidthM = 3.5;
constexpr double kSidewalkWidthM = 3.0;
constexpr double kSidewalkHeightM = 0.15;
constexpr double kRoadSurfaceZM = 0.01;
/// Turning connectors are posted at most this (30 km/h), whatever the roads around them.
constexpr double kTurnSpeedLimitMps = 8.33;

/// A node where road ends meet. A junction gets connector lanes; a joint (exactly two road ends
/// meeting head to tail with matching lanes, e.g. where a straight becomes a loop) links the
/// road lanes directly.
struct NodeSpec {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool is_junction = true;
};

/// A road: a centre line from start_node to end_node with the same number of lanes each way.
/// Roads that end at a junction must be straight (two points) so they can be cut back.
struct RoadSpec {
  std::vector<Eigen::Vector2d> centre;    ///< world frame, start to end
  std::vector<Eigen::Vector2d> tangents;  ///< unit tangent at each centre point
  int start_node = -1;
  int end_node = -1;
  int lanes_each_way = 1;
  double speed_limit_mps = 8.33;
  double HalfWidth() const { return lanes_each_way * kLaneWidthM; }
};

struct NetworkSpec {
  std::vector<NodeSpec> nodes;
  std::vector<RoadSpec> roads;
  std::vector<bool> signalised;  ///< per node; only junctions with 3+ roads may be signalised
};

/// A straight road between two nodes of the spec, sampled every ~5 m.
RoadSpec StraightRoad(const NetworkSpec& spec, int start_node, int end_node, int lanes_each_way,
                      double speed_limit_mps);

/// Junction radius of every node (0 for joints): the widest road there plus room for turning.
std::vector<double> NodeRadii(const NetworkSpec& spec);

/// A road's centre line with its junction ends cut back by the junction radius.
void CutBackCentre(const NetworkSpec& spec, const RoadSpec& road, const std::vector<double>& radius,
                   std::vector<Eigen::Vector2d>* points, std::vector<Eigen::Vector2d>* tangents);

/// Lane ids of one road, innermost (leftmost, next to the centre line) first.
struct RoadLanes {
  std::vector<int> forward;   ///< driving from start_node to end_node
  std::vector<int> backward;  ///< driving from end_node to start_node
};

/// Fills town->lanes and town->junctions (ids follow the spec's order, so it is deterministic)
/// and returns each road's lane ids. Throws std::logic_error if a lane ends up without successor.
std::vector<RoadLanes> BuildLaneGraph(const NetworkSpec& spec, Town* town);

/// Cubic Bezier from p0 (heading t0) to p1 (heading t1), sampled every ~0.5 m so that the
/// polyline's end segments are within ~2 deg of the end tangents even on tight turns.
std::vector<Eigen::Vector2d> ConnectorCurve(const Eigen::Vector2d& p0, const Eigen::Vector2d& t0,
                                            const Eigen::Vector2d& p1, const Eigen::Vector2d& t1);

/// Fills Lane::conflicts for all connectors of every junction.
void ComputeConflicts(Town* town);

/// Adds a fixed-time light (one phase per approach) to every signalised junction.
void AddTrafficLights(const NetworkSpec& spec, const std::vector<RoadLanes>& road_lanes,
                      Town* town);

}  // namespace jointsim::sim::town_detail

// Turnarounds: a driving lane that leads nowhere gets a connector onto the nearest lane back
// at the same road end, as a driver turns at the end of a cul-de-sac. Without them esmini's
// open-ended maps would send every driver into a dead end.

#include <algorithm>
#include <cmath>

#include "core/pose2.h"
#include "sim/town/opendrive/odr_build.h"
#include "sim/town/road_network.h"

namespace jointsim::sim::opendrive {
namespace {

using Eigen::Vector2d;

/// Points of a turnaround from p0 (heading h0) to p1, w to the left of p0: a right arc, a
/// left arc of at least radius 6 m through pi + 2 alpha and a right arc back, mirror
/// symmetric, so the end lies at the same distance along h0 as the start.
std::vector<Vector2d> TurnaroundCurve(const Vector2d& p0, double h0, const Vector2d& p1, double w) {
  const double radius = std::max(6.0, 0.5 * w);
  const double alpha = std::acos(std::clamp(0.5 * (w / (2.0 * radius) + 1.0), -1.0, 1.0));
  std::vector<Vector2d> local = {Vector2d::Zero()};
  Vector2d p = Vector2d::Zero();
  double h = 0.0;
  for (const auto& [curvature, angle] :
       {std::pair{-1.0 / radius, alpha}, std::pair{1.0 / radius, core::kPi + 2.0 * alpha},
        std::pair{-1.0 / radius, alpha}}) {
    if (angle <= 0.0) continue;
    const double length = angle * radius;
    const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.5)));
    for (int i = 1; i <= steps; ++i) {
      const double ds = length / steps;
      const double h1 = h + curvature * ds;
      p += Vector2d(std::sin(h1) - std::sin(h), std::cos(h) - std::cos(h1)) / curvature;
      h = h1;
      local.push_back(p);
    }
  }
  std::vector<Vector2d> points;
  const double c = std::cos(h0), s = std::sin(h0);
  const Vector2d end = local.back();
  const Vector2d target(c * (p1 - p0).x() + s * (p1 - p0).y(),
                        -s * (p1 - p0).x() + c * (p1 - p0).y());
  for (size_t i = 0; i < local.size(); ++i) {
    // Spread the residual (the map's own, ~0) along the curve so both ends are exact.
    const Vector2d q = local[i] + (target - end) * (static_cast<double>(i) / (local.size() - 1));
    points.push_back(p0 + Vector2d(c * q.x() - s * q.y(), s * q.x() + c * q.y()));
  }
  points.front() = p0;
  points.back() = p1;
  return points;
}

double PathLength(const std::vector<Vector2d>& points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

/// Cuts the last length_m off a polyline; returns the cut part (from the new end point on).
std::vector<Vector2d> SplitTail(std::vector<Vector2d>* points, double length_m) {
  std::vector<Vector2d> tail = {points->back()};
  double left = length_m;
  while (points->size() >= 2) {
    const Vector2d a = (*points)[points->size() - 2], b = points->back();
    const double d = (b - a).norm();
    if (d >= left) {
      const Vector2d cut = b + (a - b) * (left / d);
      points->back() = cut;
      tail.push_back(cut);
      break;
    }
    left -= d;
    points->pop_back();
    tail.push_back(a);
  }
  std::reverse(tail.begin(), tail.end());
  return tail;
}

/// Cuts the first length_m off a polyline; returns the cut part (up to the new start point).
std::vector<Vector2d> SplitHead(std::vector<Vector2d>* points, double length_m) {
  std::reverse(points->begin(), points->end());
  std::vector<Vector2d> head = SplitTail(points, length_m);
  std::reverse(points->begin(), points->end());
  std::reverse(head.begin(), head.end());
  return head;
}

double EndHeading(const std::vector<Vector2d>& points) {
  const Vector2d d = points.back() - points[points.size() - 2];
  return std::atan2(d.y(), d.x());
}

}  // namespace

/// The lane back is the nearest one that starts at the same road end in the other direction.
void AddTurnarounds(OdrBuild* b) {
  const size_t n = b->pieces.size();
  for (size_t i = 0; i < n; ++i) {
    if (!b->pieces[i].successors.empty()) continue;
    const Piece dead = b->pieces[i];
    // A stub too short to hold a driver besides the turnaround's run-out would let one car in
    // it starve the junction it hangs from; such lanes are dropped instead.
    if (PathLength(dead.points) < kMinTurnaroundLaneM) continue;
    int best = -1;
    double best_w = INFINITY;
    // The lane back: a lane that starts beside the dead end (at most 2 m before or after it,
    // up to 40 m to its left, e.g. the other carriageway of a divided road) heading the other
    // way, and that nothing else leads into.
    const double h = EndHeading(dead.points);
    const Vector2d forward(std::cos(h), std::sin(h)), left(-std::sin(h), std::cos(h));
    for (size_t j = 0; j < n; ++j) {
      const Piece& o = b->pieces[j];
      if (j == i || !o.predecessors.empty() || o.points.size() < 2) continue;
      const Vector2d start_dir = o.points[1] - o.points[0];
      if (start_dir.normalized().dot(forward) > -0.94) continue;  // not within ~20 deg of back
      const Vector2d d = o.points.front() - dead.points.back();
      const double w = d.dot(left);
      if (w > 0.5 && w < 40.0 && w < best_w && std::abs(d.dot(forward)) < 2.0 &&
          PathLength(o.points) >= kMinTurnaroundLaneM) {
        best = static_cast<int>(j);
        best_w = w;
      }
    }
    if (best < 0) continue;
    // The turnaround starts kTurnaroundRunOutM before the dead end and ends kTurnaroundRunOutM into
    // the lane back: those straights keep a driver waiting at its stop line clear of one swinging
    // out of the bulb beside it.
    Piece& in = b->pieces[i];
    Piece& out = b->pieces[best];
    const double cut_m =
        std::min({kTurnaroundRunOutM, 0.4 * PathLength(in.points), 0.4 * PathLength(out.points)});
    std::vector<Vector2d> tail = SplitTail(&in.points, cut_m);
    std::vector<Vector2d> head = SplitHead(&out.points, cut_m);
    const std::vector<Vector2d> bulb = TurnaroundCurve(tail.back(), EndHeading(tail), head.front(),
                                                       (head.front() - tail.back()).dot(left));
    Piece turn;
    turn.road = dead.road;
    turn.section = dead.section;
    turn.lane_id = dead.lane_id;
    turn.points = tail;
    turn.points.insert(turn.points.end(), bulb.begin() + 1, bulb.end());
    turn.points.insert(turn.points.end(), head.begin() + 1, head.end());
    turn.width_m = dead.width_m;
    turn.speed_mps = town_detail::kTurnSpeedLimitMps;
    turn.explicit_speed = true;
    turn.turnaround_junction = 0;  // numbered when the junctions are made
    turn.successors = {best};
    const int id = static_cast<int>(b->pieces.size());
    in.successors.push_back(id);
    out.predecessors.push_back(id);
    turn.predecessors = {static_cast<int>(i)};
    b->pieces.push_back(std::move(turn));
  }
}

}  // namespace jointsim::sim::opendrive

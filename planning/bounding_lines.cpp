#include "planning/bounding_lines.h"

#include <algorithm>

namespace jointsim::planning {

namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::optional<double> IntersectSegments(const Segment& path, const Segment& bound) {
  const Eigen::Vector2d r = path.b - path.a;
  const Eigen::Vector2d s = bound.b - bound.a;
  const double denominator = Cross(r, s);
  if (std::abs(denominator) < 1e-12) return std::nullopt;
  const Eigen::Vector2d qp = bound.a - path.a;
  const double t = Cross(qp, s) / denominator;
  const double u = Cross(qp, r) / denominator;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

std::vector<Eigen::Vector2d> OffsetPolyline(std::span<const Eigen::Vector2d> points,
                                            double offset_m) {
  std::vector<Eigen::Vector2d> out(points.size());
  if (points.size() < 2) {
    for (size_t i = 0; i < points.size(); ++i) out[i] = points[i] + Eigen::Vector2d(0.0, offset_m);
    return out;
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d chord =
        points[std::min(i + 1, points.size() - 1)] - points[i > 0 ? i - 1 : 0];
    const double length = chord.norm();
    const Eigen::Vector2d normal = length > 0.0
                                       ? Eigen::Vector2d(-chord.y() / length, chord.x() / length)
                                       : Eigen::Vector2d(0.0, 1.0);
    out[i] = points[i] + offset_m * normal;
  }
  return out;
}

ExtendedBound MakeExtendedBound(const core::Obstacle& obstacle, double t_est_s) {
  using core::OrientedBox;
  const auto box = obstacle.box.Corners();  // rear-right, front-right, front-left, rear-left
  const bool reversing = obstacle.velocity_mps.dot(obstacle.box.axis()) < 0.0;
  ExtendedBound bound;
  bound.extension = obstacle.velocity_mps * t_est_s;  // eq. 14
  // Seen along the motion, the trailing edge is c1-c2 and the leading edge c3-c4; the lines
  // c1->c2, c1->c3, c2->c4, c3->c4 then run around the box whichever way it moves.
  if (!reversing) {
    bound.corners = {box[OrientedBox::kRearLeft], box[OrientedBox::kRearRight],
                     box[OrientedBox::kFrontLeft], box[OrientedBox::kFrontRight]};
  } else {
    bound.corners = {box[OrientedBox::kFrontRight], box[OrientedBox::kFrontLeft],
                     box[OrientedBox::kRearRight], box[OrientedBox::kRearLeft]};
  }
  bound.corners[2] += bound.extension;
  bound.corners[3] += bound.extension;
  const auto& c = bound.corners;
  bound.lines = {Segment{c[0], c[1]}, Segment{c[0], c[2]}, Segment{c[1], c[3]},
                 Segment{c[2], c[3]}};  // eq. 15
  for (const auto& corner : c) bound.aabb.Extend(corner);
  return bound;
}

}  // namespace jointsim::planning

#include "sim/metrics/bev_iou.h"

#include <array>
#include <cmath>

namespace jointsim::sim {
namespace {

// A convex polygon of at most 8 vertices: a rectangle clipped by four half-planes.
struct Polygon {
  std::array<Eigen::Vector2d, 12> points;
  int size = 0;
  void Add(const Eigen::Vector2d& p) { points[static_cast<size_t>(size++)] = p; }
};

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Keeps the part of `in` to the left of the directed edge e0 -> e1.
Polygon ClipByEdge(const Polygon& in, const Eigen::Vector2d& e0, const Eigen::Vector2d& e1) {
  Polygon out;
  const Eigen::Vector2d d = e1 - e0;
  for (int i = 0; i < in.size; ++i) {
    const Eigen::Vector2d& p = in.points[static_cast<size_t>(i)];
    const Eigen::Vector2d& q = in.points[static_cast<size_t>((i + 1) % in.size)];
    const double sp = Cross(d, p - e0);
    const double sq = Cross(d, q - e0);
    if (sp >= 0.0) out.Add(p);
    if ((sp >= 0.0) != (sq >= 0.0)) out.Add(p + (sp / (sp - sq)) * (q - p));
  }
  return out;
}

}  // namespace

double BoxIntersectionArea(const core::OrientedBox& a, const core::OrientedBox& b) {
  Polygon poly;
  for (const auto& c : a.Corners()) poly.Add(c);
  const auto cb = b.Corners();  // counter-clockwise: the inside is to the left of each edge
  for (size_t k = 0; k < 4 && poly.size > 0; ++k) poly = ClipByEdge(poly, cb[k], cb[(k + 1) % 4]);
  double twice_area = 0.0;
  for (int i = 0; i < poly.size; ++i) {
    twice_area += Cross(poly.points[static_cast<size_t>(i)],
                        poly.points[static_cast<size_t>((i + 1) % poly.size)]);
  }
  return 0.5 * std::abs(twice_area);
}

double BevIoU(const core::OrientedBox& a, const core::OrientedBox& b) {
  const double inter = BoxIntersectionArea(a, b);
  const double uni = a.area() + b.area() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

}  // namespace jointsim::sim

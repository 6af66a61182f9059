#include "core/oriented_box.h"

#include <algorithm>
#include <cmath>

#include "core/polyline.h"

namespace jointsim::core {
namespace {

// Half the extent of box b projected onto the unit axis n.
double HalfExtentOn(const OrientedBox& b, const Eigen::Vector2d& n) {
  return 0.5 * b.length_m * std::abs(b.axis().dot(n)) +
         0.5 * b.width_m * std::abs(b.normal().dot(n));
}

}  // namespace

bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Vector2d d = b.centre - a.centre;
  for (const Eigen::Vector2d& n : {a.axis(), a.normal(), b.axis(), b.normal()}) {
    if (std::abs(d.dot(n)) > HalfExtentOn(a, n) + HalfExtentOn(b, n)) return false;
  }
  return true;
}

double BoxDistance(const OrientedBox& a, const OrientedBox& b) {
  if (BoxesOverlap(a, b)) return 0.0;
  // Two disjoint convex polygons: the least distance is between a vertex of one and an edge
  // of the other.
  const auto ca = a.Corners();
  const auto cb = b.Corners();
  double best = INFINITY;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best = std::min(best,
                      PointSegmentDistance(ca[static_cast<size_t>(i)], cb[static_cast<size_t>(j)],
                                           cb[static_cast<size_t>((j + 1) % 4)]));
      best = std::min(best,
                      PointSegmentDistance(cb[static_cast<size_t>(i)], ca[static_cast<size_t>(j)],
                                           ca[static_cast<size_t>((j + 1) % 4)]));
    }
  }
  return best;
}

}  // namespace jointsim::core

#include "core/oriented_box.h"

#include <algorithm>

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

}  // namespace jointsim::core

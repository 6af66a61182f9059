#pragma once
// Convex hull in bird's-eye view (Andrew's monotone chain). The L-shape fit runs its heading
// search on the hull only (paper, "L-shape Fitting": project to BEV, take the convex shape).

#include <Eigen/Core>
#include <vector>

namespace jointsim::perception {

using Points2d = std::vector<Eigen::Vector2d>;

/// Counter-clockwise hull of `points` without repeated or collinear vertices. `points` is
/// sorted in place (x, then y); `hull` is overwritten. Fewer than three distinct points give
/// those points.
void ConvexHull(Points2d& points, Points2d& hull);

/// Twice the signed area of the triangle (o, a, b): > 0 when o -> a -> b turns left.
inline double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace jointsim::perception

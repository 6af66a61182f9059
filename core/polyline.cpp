#include "core/polyline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/pose2.h"

namespace jointsim::core {

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

Polyline::Polyline(std::vector<Eigen::Vector2d> points) {
  for (const auto& p : points) {
    if (!points_.empty() && (p - points_.back()).norm() < 1e-3) continue;
    const double s = points_.empty() ? 0.0 : arc_lengths_m_.back() + (p - points_.back()).norm();
    points_.push_back(p);
    arc_lengths_m_.push_back(s);
  }
  if (points_.size() < 2) throw std::invalid_argument("Polyline needs two distinct points");
}

size_t Polyline::SegmentAt(double s_m) const {
  // Index i of the segment [i, i+1] that holds s.
  const auto it = std::upper_bound(arc_lengths_m_.begin(), arc_lengths_m_.end(), s_m);
  const auto i = static_cast<size_t>(std::max<std::ptrdiff_t>(it - arc_lengths_m_.begin() - 1, 0));
  return std::min(i, points_.size() - 2);
}

double Polyline::SegmentHeading(size_t i) const {
  const Eigen::Vector2d d = points_[i + 1] - points_[i];
  return std::atan2(d.y(), d.x());
}

Eigen::Vector2d Polyline::PointAt(double s_m) const {
  const size_t i = SegmentAt(s_m);
  const double seg = arc_lengths_m_[i + 1] - arc_lengths_m_[i];
  const double t = (s_m - arc_lengths_m_[i]) / seg;
  return points_[i] + t * (points_[i + 1] - points_[i]);
}

double Polyline::HeadingAt(double s_m, double blend_m) const {
  const size_t i = SegmentAt(s_m);
  const double h = SegmentHeading(i);
  // Near an interior vertex, blend toward the neighbouring segment's heading.
  if (blend_m > 0.0) {
    const double to_end = arc_lengths_m_[i + 1] - s_m;
    const double from_start = s_m - arc_lengths_m_[i];
    if (to_end < blend_m && i + 2 < points_.size()) {
      const double w = 0.5 * (1.0 - to_end / blend_m);
      return WrapAngle(h + w * WrapAngle(SegmentHeading(i + 1) - h));
    }
    if (from_start < blend_m && i > 0) {
      const double w = 0.5 * (1.0 - from_start / blend_m);
      return WrapAngle(h + w * WrapAngle(SegmentHeading(i - 1) - h));
    }
  }
  return h;
}

Polyline::Projection Polyline::Project(const Eigen::Vector2d& p) const {
  return ProjectWithin(p, -INFINITY, INFINITY);
}

Polyline::Projection Polyline::ProjectWithin(const Eigen::Vector2d& p, double s_min_m,
                                             double s_max_m) const {
  Projection best;
  best.distance_m = INFINITY;
  const size_t first = std::isfinite(s_min_m) ? SegmentAt(s_min_m) : 0;
  for (size_t i = first; i + 1 < points_.size() && arc_lengths_m_[i] <= s_max_m; ++i) {
    const Eigen::Vector2d a = points_[i];
    const Eigen::Vector2d d = points_[i + 1] - a;
    const double len = arc_lengths_m_[i + 1] - arc_lengths_m_[i];
    const double t = std::clamp((p - a).dot(d) / (len * len), 0.0, 1.0);
    const Eigen::Vector2d q = a + t * d;
    const double dist = (p - q).norm();
    if (dist < best.distance_m) {
      const Eigen::Vector2d r = p - a;
      best.distance_m = dist;
      best.s_m = arc_lengths_m_[i] + t * len;
      best.lateral_m = (d.x() * r.y() - d.y() * r.x()) / len;
    }
  }
  return best;
}

}  // namespace jointsim::core

#pragma once
// A 2-D polyline parametrised by arc length: lane centre lines and planned paths.

#include <Eigen/Core>
#include <vector>

namespace jointsim::core {

/// Distance from p to the segment [a, b] (to a when a == b).
double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);

class Polyline {
 public:
  Polyline() = default;
  /// Points closer than 1 mm to their predecessor are dropped. Needs at least two distinct points.
  explicit Polyline(std::vector<Eigen::Vector2d> points);

  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  /// Cumulative arc length at each point; front() is 0, back() is length().
  const std::vector<double>& arc_lengths() const { return arc_lengths_m_; }
  double length() const { return arc_lengths_m_.empty() ? 0.0 : arc_lengths_m_.back(); }
  bool empty() const { return points_.size() < 2; }

  /// Position at arc length s (clamped to [0, length]; extrapolated along the end segments
  /// when outside, so a vehicle just past the end keeps a sensible pose).
  Eigen::Vector2d PointAt(double s_m) const;
  /// Tangent heading at s, blended linearly across vertices over ±blend_m so it is continuous.
  double HeadingAt(double s_m, double blend_m = 1.0) const;
  /// Arc length of the closest point to p and its signed lateral offset (left positive).
  struct Projection {
    double s_m = 0.0;
    double lateral_m = 0.0;
    double distance_m = 0.0;
  };
  Projection Project(const Eigen::Vector2d& p) const;
  /// The same over the segments overlapping arc lengths [s_min, s_max] only: for tracking a
  /// vehicle along a line that loops back on itself.
  Projection ProjectWithin(const Eigen::Vector2d& p, double s_min_m, double s_max_m) const;

 private:
  size_t SegmentAt(double s_m) const;
  double SegmentHeading(size_t i) const;

  std::vector<Eigen::Vector2d> points_;
  std::vector<double> arc_lengths_m_;
};

}  // namespace jointsim::core

#include "perception/silhouette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/pose2.h"
#include "perception/bucket_sort.h"

namespace jointsim::perception {

namespace {

// A monotonic stand-in for the azimuth (the "diamond angle"): in [0, 4), anticlockwise from +x,
// one unit a quadrant.
double DiamondAngle(double x, double y) {
  if (y >= 0.0) return x >= 0.0 ? y / (x + y) : 1.0 - x / (y - x);
  return x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y);
}

}  // namespace

int AzimuthIndex::BinOf(double x, double y) {
  if (x == 0.0 && y == 0.0) return 0;
  return std::min(kBins - 1, static_cast<int>(DiamondAngle(x, y) * (kBins / 4)));
}

int AzimuthIndex::BinOfAngle(double angle_rad) {
  return BinOf(std::cos(angle_rad), std::sin(angle_rad));
}

void AzimuthIndex::Build(std::span<const Eigen::Vector3f> points,
                         const Eigen::Vector2d& sensor_xy) {
  bin_of_.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    bin_of_[i] = BinOf(points[i].x() - sensor_xy.x(), points[i].y() - sensor_xy.y());
  BucketByKey(bin_of_, kBins, offsets_, order_, cursor_);
}

namespace {

// The index of the corner of `corners` furthest clockwise (right) or anticlockwise (left) seen
// from sensor_xy, about the direction to `centre`.
size_t ExtremeIndex(const std::array<Eigen::Vector2d, 4>& corners, const Eigen::Vector2d& centre,
                    const Eigen::Vector2d& sensor_xy, bool left) {
  const Eigen::Vector2d d = centre - sensor_xy;
  const double reference = std::atan2(d.y(), d.x());
  size_t best = 0;
  double best_angle = 0.0;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Eigen::Vector2d v = corners[k] - sensor_xy;
    const double a = core::WrapAngle(std::atan2(v.y(), v.x()) - reference);
    if (k == 0 || (left ? a > best_angle : a < best_angle)) {
      best_angle = a;
      best = k;
    }
  }
  return best;
}

}  // namespace

Eigen::Vector2d ExtremeCorner(const core::OrientedBox& box, const Eigen::Vector2d& sensor_xy,
                              bool left) {
  const auto corners = box.Corners();
  return corners[ExtremeIndex(corners, box.centre, sensor_xy, left)];
}

core::OrientedBox BoundsAlong(const core::OrientedBox& box, double yaw_rad) {
  core::OrientedBox bounds{box.centre, yaw_rad, 0.0, 0.0};
  const Eigen::Vector2d axis = bounds.axis(), normal = bounds.normal();
  for (const Eigen::Vector2d& c : box.Corners()) {
    bounds.length_m = std::max(bounds.length_m, 2.0 * std::abs((c - box.centre).dot(axis)));
    bounds.width_m = std::max(bounds.width_m, 2.0 * std::abs((c - box.centre).dot(normal)));
  }
  return bounds;
}

core::OrientedBox CompleteFromWholeEnd(const core::OrientedBox& box, const core::OrientedBox& seen,
                                       bool left_cut, const Eigen::Vector2d& sensor_xy) {
  // The hidden part lies behind the occluder, in the azimuths beyond the cut: along the axis
  // where the seen part falls short of the box by the most across the line of sight (a far car
  // whose length runs along it is hidden across its width). A single face seen across an axis
  // (thinner than kThinM) falls short by the vehicle's own depth there, which no occluder hides.
  constexpr double kThinM = 0.5;
  constexpr double kShortM = 0.1;
  const core::OrientedBox extent = BoundsAlong(seen, box.yaw_rad);
  const double short_length = extent.length_m >= kThinM ? box.length_m - extent.length_m : 0.0;
  const double short_width = extent.width_m >= kThinM ? box.width_m - extent.width_m : 0.0;
  if (std::max(short_length, short_width) <= kShortM) return box;
  // Across the line of sight, towards the cut side.
  const Eigen::Vector2d d = (seen.centre - sensor_xy).normalized();
  const Eigen::Vector2d across =
      left_cut ? Eigen::Vector2d(-d.y(), d.x()) : Eigen::Vector2d(d.y(), -d.x());
  const bool along_length = short_length * std::abs(box.axis().dot(across)) >=
                            short_width * std::abs(box.normal().dot(across));
  Eigen::Vector2d u = along_length ? box.axis() : box.normal();
  if (u.dot(across) < 0.0) u = -u;
  const double size = along_length ? box.length_m : box.width_m;
  // The box's end away from the hidden one passes through the seen part's whole end.
  const Eigen::Vector2d whole = ExtremeCorner(seen, sensor_xy, /*left=*/!left_cut);
  core::OrientedBox out = box;
  out.centre += ((whole - box.centre).dot(u) + 0.5 * size) * u;
  return out;
}

SilhouetteCuts FindCuts(const BoxFit& fit, std::span<const Eigen::Vector3f> points,
                        std::span<const int32_t> labels, const AzimuthIndex& index,
                        const Eigen::Vector2d& sensor_xy, double sensor_z,
                        const SilhouetteConfig& config) {
  const auto cut = [&](bool left) {
    const Eigen::Vector2d corner = ExtremeCorner(fit.observed, sensor_xy, left);
    const Eigen::Vector2d v = corner - sensor_xy;
    const double range = v.norm();
    const double azimuth = std::atan2(v.y(), v.x());
    const double max_range = range - config.nearer_m;
    if (max_range <= 0.5) return false;
    // The ray to the body at the corner, as a slope of height over range (before atan2).
    const double slope =
        std::tan(std::atan2(config.body_height_m - sensor_z, range) - config.tolerance_rad);
    const double beyond = left ? config.window_rad : -config.window_rad;
    const double inside = -0.25 * beyond;
    const double from = left ? azimuth + inside : azimuth + beyond;
    const double to = left ? azimuth + beyond : azimuth + inside;
    return index.AnyIn(from, to, [&](int32_t i) {
      if (labels[static_cast<size_t>(i)] == fit.cluster) return false;
      const Eigen::Vector3f& p = points[static_cast<size_t>(i)];
      const double r = std::hypot(p.x() - sensor_xy.x(), p.y() - sensor_xy.y());
      return r < max_range && r >= 0.5 && static_cast<double>(p.z()) - sensor_z >= slope * r;
    });
  };
  SilhouetteCuts cuts;
  if (fit.occluded) return cuts;
  cuts.right = cut(false);
  cuts.left = cut(true);
  return cuts;
}

}  // namespace jointsim::perception

#include "perception/classifier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/polyline.h"
#include "core/pose2.h"

namespace jointsim::perception {

std::string_view ClassReasonName(ClassReason reason) {
  switch (reason) {
    case ClassReason::kVehicle:
      return "vehicle";
    case ClassReason::kTooFewPoints:
      return "too_few_points";
    case ClassReason::kTooManyPoints:
      return "too_many_points";
    case ClassReason::kTooShort:
      return "too_short";
    case ClassReason::kTooLong:
      return "too_long";
    case ClassReason::kTooWide:
      return "too_wide";
    case ClassReason::kTooLarge:
      return "too_large";
    case ClassReason::kTooSquare:
      return "too_square";
    case ClassReason::kNotTruck:
      return "not_truck";
    case ClassReason::kWall:
      return "wall";
    case ClassReason::kTooTall:
      return "too_tall";
    case ClassReason::kTooLow:
      return "too_low";
    case ClassReason::kFloating:
      return "floating";
  }
  return "unknown";
}

bool CouldBeVehicle(const Points3f& points, const int32_t* indices, int count,
                    const ClassifierConfig& config) {
  if (count < config.min_points || count > config.max_points) return false;
  const Eigen::Vector3f& first = points[static_cast<size_t>(indices[0])];
  Eigen::Vector3f lo = first, hi = first;
  for (int k = 1; k < count; ++k) {
    const Eigen::Vector3f& p = points[static_cast<size_t>(indices[k])];
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // The observed rectangle's centre lies inside the points' bounding square, so no further
  // from the ego than its furthest corner: the slack Classify can grant a top is at most this
  // (bottoms get slack only in the truck rule, below max_bottom_m).
  const double far_m = std::hypot(std::max(std::abs(lo.x()), std::abs(hi.x())),
                                  std::max(std::abs(lo.y()), std::abs(hi.y())));
  const double slack = RangeSlack(config, far_m);
  const double max_bottom = std::max(config.max_bottom_m, config.occluded_max_bottom_m);
  if (hi.z() > config.max_top_m || hi.z() < config.min_top_m - slack || lo.z() > max_bottom) {
    return false;
  }
  // Any rectangle holding the points has a diagonal at least as long as their bounding
  // square's longer side; an allowed one has a diagonal of at most hypot(max length, width).
  const double side = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  return side <= std::hypot(config.max_length_m, config.max_width_m);
}

ClassReason Classify(const BoxFit& fit, const ClassifierConfig& config) {
  const double length = fit.observed.length_m;  // observed: length >= width
  const double width = fit.observed.width_m;
  if (fit.num_points < config.min_points) return ClassReason::kTooFewPoints;
  if (fit.num_points > config.max_points) return ClassReason::kTooManyPoints;
  if (length < config.min_length_m) return ClassReason::kTooShort;
  if (length > config.max_length_m) return ClassReason::kTooLong;
  if (width > config.max_width_m) return ClassReason::kTooWide;
  const bool long_vehicle = length > config.long_min_length_m;
  // Rules that keep a cluster relax only for deep ones (thin fences are as high as far cars);
  // the wall rule, which rejects, relaxes for all.
  const double range_slack = RangeSlack(config, fit.observed.centre.norm());
  const double slack = width >= config.range_slack_min_width_m ? range_slack : 0.0;
  if (length * width > (long_vehicle ? config.long_max_area_m2 : config.max_area_m2)) {
    return ClassReason::kTooLarge;
  }
  if (length >= config.square_min_length_m && width > config.max_aspect_ratio * length) {
    return ClassReason::kTooSquare;
  }
  if (long_vehicle &&
      (width < config.long_min_width_m || fit.z_max_m < config.long_min_top_m - slack)) {
    return ClassReason::kNotTruck;
  }
  // A truck-sized cluster that does not come down to the ground floats: its lower part may be
  // hidden (SelectVehicles decides), or it is a wall above a fence.
  const bool long_floating = long_vehicle && fit.z_min_m > config.long_max_bottom_m + slack;
  if (length >= config.wall_min_length_m && width < config.wall_max_width_m &&
      fit.z_max_m >= config.wall_min_top_m - range_slack) {
    return ClassReason::kWall;
  }
  if (fit.z_max_m > config.max_top_m) return ClassReason::kTooTall;
  if (fit.z_max_m < config.min_top_m - slack ||
      (fit.z_max_m < config.min_top_m &&
       fit.z_max_m - fit.z_min_m < config.range_slack_min_height_m)) {
    return ClassReason::kTooLow;
  }
  if (long_floating || fit.z_min_m > config.max_bottom_m) return ClassReason::kFloating;
  return ClassReason::kVehicle;
}

namespace {

// Azimuth interval [lo, hi] (rad, about the bearing of `reference`) and nearest range of a box.
struct AzimuthSpan {
  double lo = 0.0, hi = 0.0, nearest_m = 0.0;
};

AzimuthSpan SpanOf(const core::OrientedBox& box, const Eigen::Vector2d& sensor_xy,
                   double reference_rad) {
  AzimuthSpan span{std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()};
  for (const Eigen::Vector2d& c : box.Corners()) {
    const Eigen::Vector2d d = c - sensor_xy;
    const double a = core::WrapAngle(std::atan2(d.y(), d.x()) - reference_rad);
    span.lo = std::min(span.lo, a);
    span.hi = std::max(span.hi, a);
    span.nearest_m = std::min(span.nearest_m, d.norm());
  }
  return span;
}

}  // namespace

double OcclusionShare(const core::OrientedBox& far, const core::OrientedBox& near,
                      const Eigen::Vector2d& sensor_xy) {
  const Eigen::Vector2d d = far.centre - sensor_xy;
  const double reference = std::atan2(d.y(), d.x());
  const AzimuthSpan f = SpanOf(far, sensor_xy, reference);
  const AzimuthSpan n = SpanOf(near, sensor_xy, reference);
  // A box around the sensor or across the far side (|azimuth| near pi) occludes nothing here.
  if (n.nearest_m >= f.nearest_m || n.hi - n.lo > core::kPi || f.hi <= f.lo) return 0.0;
  return std::max(0.0, std::min(f.hi, n.hi) - std::max(f.lo, n.lo)) / (f.hi - f.lo);
}

double StaticOcclusionShare(const BoxFit& far, std::span<const Eigen::Vector3f> points,
                            const Eigen::Vector2d& sensor_xy, double sensor_z,
                            double tolerance_rad) {
  constexpr int kBins = 16;
  constexpr double kNearerM = 0.3;
  const Eigen::Vector2d d = far.observed.centre - sensor_xy;
  const double reference = std::atan2(d.y(), d.x());
  const AzimuthSpan f = SpanOf(far.observed, sensor_xy, reference);
  if (!(f.hi > f.lo) || f.hi - f.lo > core::kPi) return 0.0;
  // The box's nearest point (an edge's, nearer than its corners when seen broadside): the
  // cluster's own points all lie beyond it, so they never count as what hides it.
  const auto corners = far.observed.Corners();
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < corners.size(); ++i) {
    nearest = std::min(nearest, core::PointSegmentDistance(sensor_xy, corners[i],
                                                           corners[(i + 1) % corners.size()]));
  }
  // The ray through the lowest return, and the wedge of the span (cheap tests before atan2).
  const double bottom_elevation = std::atan2(far.z_min_m - sensor_z, nearest) - tolerance_rad;
  const double max_range = nearest - kNearerM;
  const Eigen::Vector2d lo_dir(std::cos(reference + f.lo), std::sin(reference + f.lo));
  const Eigen::Vector2d hi_dir(std::cos(reference + f.hi), std::sin(reference + f.hi));
  std::array<bool, kBins> covered{};
  int count = 0;
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector2d v(p.x() - sensor_xy.x(), p.y() - sensor_xy.y());
    if (v.dot(d) <= 0.0) continue;
    const double r = v.norm();
    if (r >= max_range || r < 0.5) continue;
    if (lo_dir.x() * v.y() - lo_dir.y() * v.x() < 0.0) continue;  // clockwise of lo
    if (v.x() * hi_dir.y() - v.y() * hi_dir.x() < 0.0) continue;  // anticlockwise of hi
    if (std::atan2(static_cast<double>(p.z()) - sensor_z, r) < bottom_elevation) continue;
    const double a = core::WrapAngle(std::atan2(v.y(), v.x()) - reference);
    const int bin = std::clamp(static_cast<int>((a - f.lo) / (f.hi - f.lo) * kBins), 0, kBins - 1);
    if (!covered[static_cast<size_t>(bin)]) {
      covered[static_cast<size_t>(bin)] = true;
      ++count;
    }
  }
  return static_cast<double>(count) / kBins;
}

core::OrientedBox OccludedBox(const core::OrientedBox& observed, const core::OrientedBox& completed,
                              const Eigen::Vector2d& sensor_xy, double min_length_m,
                              double min_width_m, double setback_m) {
  core::OrientedBox box = completed;
  box.length_m = std::max(box.length_m, min_length_m);
  box.width_m = std::max(box.width_m, min_width_m);
  box.centre = observed.centre;
  // The box axis nearer the line of sight, pointing away from the sensor, and the box's and
  // the seen part's extents along it.
  const Eigen::Vector2d sight = observed.centre - sensor_xy;
  const bool along_length = std::abs(sight.dot(box.axis())) >= std::abs(sight.dot(box.normal()));
  Eigen::Vector2d depth = along_length ? box.axis() : box.normal();
  if (sight.dot(depth) < 0.0) depth = -depth;
  const double extent = along_length ? box.length_m : box.width_m;
  double near = std::numeric_limits<double>::infinity();
  double far = -near;
  for (const Eigen::Vector2d& c : observed.Corners()) {
    const double s = (c - observed.centre).dot(depth);
    near = std::min(near, s);
    far = std::max(far, s);
  }
  // Starts setback_m before the seen part, or later if the box would end before it does.
  const double start = std::max(near - setback_m, far - extent);
  box.centre += (start + 0.5 * extent) * depth;
  return box;
}

void SelectVehicles(const std::vector<BoxFit>& fits, const ClassifierConfig& config,
                    const LShapeConfig& lshape, std::vector<BoxFit>& detections,
                    std::span<const Eigen::Vector3f> non_ground) {
  detections.clear();
  for (const BoxFit& fit : fits) {
    if (IsVehicle(fit, config)) detections.push_back(fit);
  }
  const size_t kept = detections.size();
  for (const BoxFit& fit : fits) {
    if (Classify(fit, config) != ClassReason::kFloating ||
        fit.z_min_m > config.occluded_max_bottom_m ||
        fit.observed.width_m < config.occluded_min_width_m) {
      continue;
    }
    // Hidden behind another vehicle; a piece inside a vehicle's completed box (a roof that the
    // shallow rays split off its body) is not a vehicle of its own.
    bool hidden = false, own_part = false;
    for (size_t k = 0; k < kept; ++k) {
      own_part = own_part || core::BoxesOverlap(fit.observed, detections[k].box);
      hidden = hidden || OcclusionShare(fit.observed, detections[k].observed,
                                        lshape.sensor_xy_ego) >= config.occluded_min_overlap;
    }
    if (own_part) continue;
    hidden = hidden ||
             (config.occluded_by_static && !non_ground.empty() &&
              StaticOcclusionShare(fit, non_ground, lshape.sensor_xy_ego, config.sensor_z_m,
                                   config.occluder_tolerance_rad) >= config.occluded_min_overlap);
    if (!hidden) continue;
    BoxFit& d = detections.emplace_back(fit);
    d.occluded = true;
    d.box = OccludedBox(fit.observed, fit.box, lshape.sensor_xy_ego, lshape.min_length_m,
                        lshape.min_width_m, config.occluded_setback_m);
  }
}

}  // namespace jointsim::perception

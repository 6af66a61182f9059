#include "perception/classifier.h"

#include <algorithm>
#include <cmath>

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
  if (hi.z() > config.max_top_m || hi.z() < config.min_top_m || lo.z() > config.max_bottom_m) {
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
  if (length * width > config.max_area_m2) return ClassReason::kTooLarge;
  if (length >= config.square_min_length_m && width > config.max_aspect_ratio * length) {
    return ClassReason::kTooSquare;
  }
  if (fit.z_max_m > config.max_top_m) return ClassReason::kTooTall;
  if (fit.z_max_m < config.min_top_m) return ClassReason::kTooLow;
  if (fit.z_min_m > config.max_bottom_m) return ClassReason::kFloating;
  return ClassReason::kVehicle;
}

}  // namespace jointsim::perception

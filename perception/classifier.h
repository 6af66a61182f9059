#pragma once
// Stage 5 (paper, "Rule-based Classifier"): thresholds on the number of points, the width,
// length, area and width-to-length ratio of the BEV box, plus the cluster's height, keep the
// vehicles and reject walls, fences, poles and trees.

#include <string_view>

#include "perception/lshape.h"

namespace jointsim::perception {

struct ClassifierConfig {
  int min_points = 8;                ///< after down-sampling: a car at 45 m still gives ~30
  int max_points = 6000;             ///< a car at 5 m gives ~1500 voxels
  double min_length_m = 0.8;         ///< longer observed side: poles and trunks are shorter
  double max_length_m = 7.0;         ///< walls, fences and hedges are longer
  double max_width_m = 3.0;          ///< shorter observed side
  double max_area_m2 = 16.0;         ///< observed rectangle (7 m x 2.3 m at most)
  double max_aspect_ratio = 0.8;     ///< width / length, applied from square_min_length_m up:
  double square_min_length_m = 3.0;  ///< large square clusters are canopies and building corners
  double max_top_m = 2.7;            ///< ego frame z: cars and vans (<= 2.5 m) are below (a no-op
                                     ///< under the default 2.1 m region ceiling)
  double min_top_m = 1.3;            ///< the cluster must reach this high: cars are >= 1.3 m,
                                     ///< garden walls and fences lower
  double max_bottom_m = 1.0;         ///< the cluster must come down near the ground (canopies)
};

enum class ClassReason {
  kVehicle,
  kTooFewPoints,
  kTooManyPoints,
  kTooShort,
  kTooLong,
  kTooWide,
  kTooLarge,
  kTooSquare,
  kTooTall,
  kTooLow,
  kFloating,
};

std::string_view ClassReasonName(ClassReason reason);

/// The first rule the fit breaks, or kVehicle.
ClassReason Classify(const BoxFit& fit, const ClassifierConfig& config);

/// The rules that need no box, on a cluster's raw points: false only when Classify would reject
/// the cluster's box anyway (point count, height, or a bounding square too large for any
/// allowed rectangle), so the L-shape fit can skip it.
bool CouldBeVehicle(const Points3f& points, const int32_t* indices, int count,
                    const ClassifierConfig& config);

inline bool IsVehicle(const BoxFit& fit, const ClassifierConfig& config) {
  return Classify(fit, config) == ClassReason::kVehicle;
}

}  // namespace jointsim::perception

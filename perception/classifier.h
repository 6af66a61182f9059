#pragma once
// Stage 5 (paper, "Rule-based Classifier"): thresholds on the number of points, the width,
// length, area and width-to-length ratio of the BEV box, plus the cluster's height, keep the
// vehicles and reject walls, fences, poles and trees. Two rules need more than one cluster's
// box: a long cluster must look like a truck (tall, down to the ground, with some depth), and a
// cluster with no low points is a vehicle when a nearer vehicle hides its lower part.

#include <algorithm>
#include <span>
#include <string_view>
#include <vector>

#include "perception/lshape.h"

namespace jointsim::perception {

struct ClassifierConfig {
  int min_points = 8;                ///< after down-sampling: a car at 45 m still gives ~30
  int max_points = 6000;             ///< a car at 5 m gives ~1500 voxels
  double min_length_m = 0.8;         ///< longer observed side: poles and trunks are shorter
  double max_length_m = 8.0;         ///< walls, fences and hedges are longer (trucks: 7.4 m)
  double max_width_m = 3.0;          ///< shorter observed side
  double max_area_m2 = 16.0;         ///< observed rectangle (a van with mirrors: 5.6 x 2.3 m)
  double max_aspect_ratio = 0.8;     ///< width / length, applied from square_min_length_m up:
  double square_min_length_m = 3.0;  ///< large square clusters are canopies and building corners
  double max_top_m = 2.7;            ///< ego frame z: cars and vans (<= 2.5 m) are below (a no-op
                                     ///< under the default 2.1 m region ceiling)
  double min_top_m = 1.3;            ///< the cluster must reach this high: cars are >= 1.3 m,
                                     ///< garden walls and fences lower
  double max_bottom_m = 1.0;         ///< the cluster must come down near the ground (canopies)
  // Long vehicles (trucks): longer than any car, so they must look like a truck, not a wall.
  double long_min_length_m = 6.0;  ///< clusters longer than this (cars and vans <= 5.6 m) ...
  double long_max_area_m2 = 22.0;  ///< ... may cover up to this (a truck with mirrors) ...
  double long_min_width_m = 0.8;   ///< ... if this deep (walls and fences are thin) ...
  double long_min_top_m = 1.9;     ///< ... this tall (the truck reaches the region ceiling) ...
  double long_max_bottom_m = 0.5;  ///< ... and down to the ground, else it floats: kept only
                                   ///< when a nearer vehicle or wall hides its lower part (as a
                                   ///< car's top seen over a car), not as a wall above a fence
  // A thin cluster this long at least, up to the region ceiling, is a wall: a car's side
  // comes with its roof, a van's and a truck's with the wheels and body below (town clouds
  // within 30 m: 12 wall clusters, no vehicle).
  double wall_min_length_m = 3.0;
  double wall_max_width_m = 0.3;
  double wall_min_top_m = 2.0;
  // Vehicles seen over a nearer vehicle show only their upper part.
  double occluded_max_bottom_m = 1.8;  ///< a cluster this low at most may be such a vehicle ...
  double occluded_min_width_m = 0.3;   ///< ... if this deep (a roof; wall tops are thin) ...
  double occluded_min_overlap = 0.5;   ///< ... and this much of its azimuth span lies behind
                                       ///< a nearer vehicle detection
  double occluded_setback_m = 0.5;     ///< such a vehicle's box starts at most this much nearer
                                       ///< the sensor than its seen part: a sloping rear window
                                       ///< sets an SUV's roof back from its bumper (a van's upper
                                       ///< rear is its rear: 0 would place the queue's van best)
  // ... or behind anything nearer — a garden wall, a hedge, a parked van — that rises to the
  // ray below its lowest return: nearer non-ground points over occluded_min_overlap of its
  // azimuth span whose elevation from the sensor is at least that ray's, less the tolerance
  // (about one beam spacing: the HDL-64E's are 0.4-0.5 deg). sensor_z_m is the lidar's height
  // in the ego frame (the sim's mount).
  bool occluded_by_static = true;
  double occluder_tolerance_rad = 0.0087;
  double sensor_z_m = 1.9;
  // Far clusters are sparse in height: the highest return on a vehicle is below its roof, and
  // the lowest above its sill, by up to one beam spacing times the range (the HDL-64E's beams
  // are 0.33-0.5 deg apart: 0.35 m at 40 m). The height rules (tops at least, bottoms at most)
  // are relaxed by this much per metre beyond range_slack_from_m (the BEV distance of the
  // observed rectangle's centre from the ego).
  double range_slack_per_m = 0.0087;       ///< tan(0.5 deg)
  double range_slack_from_m = 20.0;        ///< nearer, the rules' own margins cover it
  double range_slack_min_width_m = 0.3;    ///< only clusters this deep: fences and garden walls
                                           ///< as high as a far car's top returns are thin
  double range_slack_min_height_m = 0.45;  ///< ... and this tall, when the slack is what keeps
                                           ///< them (hedge tops over a nearer wall are not)
};

/// How far the height rules are relaxed for a cluster `range_m` from the ego, m.
inline double RangeSlack(const ClassifierConfig& config, double range_m) {
  return config.range_slack_per_m * std::max(0.0, range_m - config.range_slack_from_m);
}

enum class ClassReason {
  kVehicle,
  kTooFewPoints,
  kTooManyPoints,
  kTooShort,
  kTooLong,
  kTooWide,
  kTooLarge,
  kTooSquare,
  kNotTruck,
  kWall,
  kTooTall,
  kTooLow,
  kFloating,
};

std::string_view ClassReasonName(ClassReason reason);

/// The first rule the fit breaks, or kVehicle.
ClassReason Classify(const BoxFit& fit, const ClassifierConfig& config);

/// The rules that need no box, on a cluster's raw points: false only when Classify would reject
/// the cluster's box anyway (point count, height, or a bounding square too large for any
/// allowed rectangle), so the L-shape fit can skip it. Floating clusters low enough to be an
/// occluded vehicle pass.
bool CouldBeVehicle(const Points3f& points, const int32_t* indices, int count,
                    const ClassifierConfig& config);

inline bool IsVehicle(const BoxFit& fit, const ClassifierConfig& config) {
  return Classify(fit, config) == ClassReason::kVehicle;
}

/// The share of `far`'s azimuth span (seen from sensor_xy) covered by `near`'s, when `near`'s
/// nearest corner is nearer than `far`'s; 0 otherwise.
double OcclusionShare(const core::OrientedBox& far, const core::OrientedBox& near,
                      const Eigen::Vector2d& sensor_xy);

/// Stage 5 on a frame's fits: appends to `detections` the fits Classify keeps, then those
/// floating only because a kept vehicle hides their lower part (flagged `occluded`), in fit
/// order within each group. The seen corner of such a part is no corner of the vehicle, so its
/// box is completed about the seen part across the line of sight, and along it away from the
/// sensor from occluded_setback_m before the seen part's near edge (OccludedBox).

/// The share of `far`'s azimuth span (seen from the sensor at sensor_xy, height sensor_z) over
/// which `points` nearer than its observed box's nearest point (by more than 0.3 m) rise to the
/// ray through its lowest return (`far.z_min_m` at that point's range), less tolerance_rad: what
/// hides its lower part. The span is cut in 16 bins; a bin counts once one such point lies in it.
double StaticOcclusionShare(const BoxFit& far, std::span<const Eigen::Vector3f> points,
                            const Eigen::Vector2d& sensor_xy, double sensor_z,
                            double tolerance_rad);

/// The box of a vehicle of which only `observed` shows over a nearer one: the box's axes and
/// size (`completed`'s, at least min_length_m x min_width_m) placed as SelectVehicles says.
core::OrientedBox OccludedBox(const core::OrientedBox& observed, const core::OrientedBox& completed,
                              const Eigen::Vector2d& sensor_xy, double min_length_m,
                              double min_width_m, double setback_m);

/// `non_ground`: the points the fits came from, for occluded_by_static (none: that rule is off).
void SelectVehicles(const std::vector<BoxFit>& fits, const ClassifierConfig& config,
                    const LShapeConfig& lshape, std::vector<BoxFit>& detections,
                    std::span<const Eigen::Vector3f> non_ground = {});

}  // namespace jointsim::perception

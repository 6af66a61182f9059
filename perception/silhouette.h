#pragma once
// Which ends of a vehicle's silhouette something nearer hides. Seen from the sensor, a cluster
// spans an interval of azimuth; at each end either the vehicle ends, or a nearer object (a car
// passing in front, a parked van, the corner of a wall) begins and hides the rest of it. A box
// fitted to the seen part is then short at that end, and its nearest corner is no corner of the
// vehicle: completed from there (the L-shape's and the tracker's rule), the box's centre moves as
// the hidden part grows. A car parked 20 m off the 5-minute drive read 4.5 m/s backwards, and
// turned round, while a van drove between it and the ego. The tracker completes such boxes from
// the end that is seen whole instead (Tracker::MeasuredCentre).
//
// An end is cut when a point of another cluster (or a noise point) lies within window_rad beyond
// it, at least nearer_m nearer than the seen part's extreme corner there, and rises to the ray
// from the sensor to body_height_m over the ground at that corner (less tolerance_rad): it hides
// the vehicle's body there. A low wall or a curb the vehicle is seen over does not.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "perception/lshape.h"

namespace jointsim::perception {

struct SilhouetteConfig {
  bool enabled = true;
  double window_rad = 0.0175;     ///< beyond each end (1 deg; the fitted corner may lie 0.2 m,
                                  ///< 0.6 deg at 20 m, beyond the last point, and the HDL-64E's
                                  ///< columns are 0.35 deg apart)
  double nearer_m = 0.5;          ///< an occluder is this much nearer than the end's corner
  double body_height_m = 1.0;     ///< ... and hides the ray to this height over the ground
  double tolerance_rad = 0.0087;  ///< ... less this (about a beam spacing)
};

/// Points binned by their azimuth around the sensor: a counting sort by a pseudo-angle (no
/// trigonometry per point), 4096 bins of 0.05-0.1 deg.
class AzimuthIndex {
 public:
  static constexpr int kBins = 4096;

  void Build(std::span<const Eigen::Vector3f> points, const Eigen::Vector2d& sensor_xy);

  /// Calls visit(i) for the index i of every point in the bins from the one of azimuth from_rad
  /// anticlockwise to the one of to_rad (wrapping through pi), until visit returns true; returns
  /// whether one did.
  template <typename Visit>
  bool AnyIn(double from_rad, double to_rad, Visit&& visit) const {
    if (offsets_.empty()) return false;
    const int last = BinOfAngle(to_rad);
    for (int b = BinOfAngle(from_rad);; b = (b + 1) % kBins) {
      for (int32_t k = offsets_[static_cast<size_t>(b)]; k < offsets_[static_cast<size_t>(b) + 1];
           ++k) {
        if (visit(order_[static_cast<size_t>(k)])) return true;
      }
      if (b == last) return false;
    }
  }

  /// The bin of the direction (x, y) from the sensor (0 for the sensor itself).
  static int BinOf(double x, double y);
  static int BinOfAngle(double angle_rad);

 private:
  std::vector<int32_t> offsets_;  ///< bin b holds order_[offsets_[b] .. offsets_[b + 1])
  std::vector<int32_t> order_;    ///< point indices by bin, in input order within a bin
  std::vector<int32_t> bin_of_;   ///< scratch: each point's bin ...
  std::vector<int32_t> cursor_;   ///< ... and the sort's cursors
};

struct SilhouetteCuts {
  bool right = false;  ///< the seen part's clockwise end, seen from the sensor, is hidden
  bool left = false;   ///< its anticlockwise end
};

/// The cut ends of `fit`'s observed box: `points` (ego frame) are indexed by `index`, and
/// `labels[i]` is point i's cluster (fit.cluster's own points are never an occluder).
SilhouetteCuts FindCuts(const BoxFit& fit, std::span<const Eigen::Vector3f> points,
                        std::span<const int32_t> labels, const AzimuthIndex& index,
                        const Eigen::Vector2d& sensor_xy, double sensor_z,
                        const SilhouetteConfig& config);

/// The corner of `box` furthest clockwise (right) or anticlockwise (left) seen from sensor_xy.
Eigen::Vector2d ExtremeCorner(const core::OrientedBox& box, const Eigen::Vector2d& sensor_xy,
                              bool left);

/// The smallest box with yaw yaw_rad around `box`.
core::OrientedBox BoundsAlong(const core::OrientedBox& box, double yaw_rad);

/// `box`, a vehicle's box (its size) completed from the part `seen`, moved along the axis where
/// the seen part falls short of it until its end there passes through the extreme corner of the
/// seen part's whole end (the right one when left_cut): the rest of it lies behind the occluder.
/// Unmoved when the seen part falls short of it by 0.1 m at most.
core::OrientedBox CompleteFromWholeEnd(const core::OrientedBox& box, const core::OrientedBox& seen,
                                       bool left_cut, const Eigen::Vector2d& sensor_xy);

}  // namespace jointsim::perception

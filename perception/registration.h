#pragma once
// A tracked vehicle's speed measured from its points: the outline its clusters show in two
// consecutive frames is registered, and the displacement along the track's heading over dt is
// a speed the filter takes as a measurement of its own (tracker.h). The box centre alone is a
// poor speed sensor: the L-shape's seen corner jumps between the car's ends and its far sides
// come from the track's size, so the centre carries 0.2 m of noise and a speed differenced
// from it at 20 Hz about 5 m/s; the filter then lags a car pulling away by 0.3-0.7 m/s for two
// seconds. The points of a car's body panels are fixed on the car, so their shift from one
// frame to the next is its motion.
//
// The outline: a cluster's points between bottom_m and top_m above the ground (bumpers and doors,
// below the bonnet and the windows: vertical panels, whose points lie on the car wherever the rings
// cross them; a bonnet's or roof's lie where the rings do), seen from above, each with the normal
// of the line through its neighbours (2-D PCA within normal_radius_m). The registration is
// point-to-line ICP over the translation (Chen and Medioni 1992; Censi's 2-D PL-ICP uses the same
// error): each previous outline point is paired with the nearest current one within max_pair_m (and
// within max_residual_m of its line: a part seen in one frame only pairs with nothing), and the
// translation t minimises
//   sum_i (n_i . (q_i + t - p_i))^2 + prior_weight |t - t0|^2,
// where t0 is the track's predicted displacement: along a direction no normal constrains (a
// car seen only from its side, a straight line) the result stays at the prediction, and the
// normals' scatter tells how much each direction was measured (Information).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "perception/ground.h"

namespace jointsim::perception {

struct RegistrationConfig {
  bool enabled = true;
  double bottom_m = 0.3;         ///< the outline: points this far above the ground plane ...
  double top_m = 0.9;            ///< ... up to this (a car's bonnet is ~0.9 m above the ground)
  double normal_radius_m = 0.4;  ///< neighbours for a point's normal
  double min_linearity = 0.8;    ///< 1 - l_min / l_max of the neighbours' scatter, at least: a
                                 ///< point on a panel (a corner's or a blob's has no normal)
  double max_pair_m = 0.3;       ///< pairs further apart are not used ...
  double max_residual_m = 0.08;  ///< ... nor pairs further than this from the line
  int iterations = 8;
  double prior_weight = 0.5;     ///< per pair, of the predicted displacement (1 / N of a pair each)
  int min_pairs = 10;            ///< fewer pairs: no measurement
  double point_std_m = 0.02;     ///< the registration's error along a fully measured direction
  double min_information = 0.2;  ///< along the heading, at least (a fraction of the pairs)
  double gate_sigma = 4.0;       ///< a speed further than this many innovation stds is not used
};

/// A cluster's outline in the ego frame of its frame, and its normals (unit, one per point).
struct Outline {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> normals;
  void clear() {
    points.clear();
    normals.clear();
  }
};

/// Buffers kept by the caller.
struct RegistrationWorkspace {
  std::vector<Eigen::Vector2d> band;
  /// A grid over the target's points: each point's cell, and the points by cell (BucketByKey).
  std::vector<int32_t> cell_of, cell_start, cell_points, cell_cursor;
};

/// The outline of the cluster points[indices[0..count)] (ego frame), heights from `ground`.
void ExtractOutline(std::span<const Eigen::Vector3f> points, const int32_t* indices, int count,
                    const GroundPlane& ground, const RegistrationConfig& config,
                    RegistrationWorkspace& workspace, Outline& out);

struct Registration {
  bool ok = false;
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  int pairs = 0;
  /// The pairs' normal scatter sum n n^T over the pairs, divided by their number: u^T I u in
  /// [0, 1] is the share of the pairs that measure direction u.
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  double Information(const Eigen::Vector2d& unit) const { return unit.dot(information * unit); }
};

/// The translation that moves `previous` (already in the current frame, turned by the
/// predicted yaw change) onto `current`, from the predicted `initial` displacement.
Registration RegisterOutlines(std::span<const Eigen::Vector2d> previous, const Outline& current,
                              const Eigen::Vector2d& initial, const RegistrationConfig& config,
                              RegistrationWorkspace& workspace);

}  // namespace jointsim::perception

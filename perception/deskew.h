#pragma once
// Stage 0: de-skew. A spinning lidar fires its columns one after another over the revolution
// and reports every point in the sensor frame of the moment it was fired, so a static wall seen
// while driving is sheared by the ego's motion during the sweep (0.75 m per revolution at
// 15 m/s and 20 Hz). This stage moves each point into the ego frame at the revolution's end
// (the frame's stamp, the frame everything downstream works in) with the ego's odometry alone
// - speed and yaw rate, as a car's CAN bus gives them, never ground-truth poses: over a point's
// age the ego drove the constant-turn-rate arc of EgoIncrement (ego_motion.h, eq. 2).
//
// Static surfaces come out where they are at the stamp. Moving vehicles do not: each of their
// points stays where the vehicle was when it was fired, up to one revolution behind its position
// at the stamp - a car following at 15 m/s straddles the seam behind and comes in two halves
// 0.75 m apart. Their motion is not in the odometry; it is in the tracker. The second, optional
// step moves the points of each confirmed moving track by the track's predicted velocity over
// the point's age, which joins the halves and puts every tracked car where it is at the stamp.

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "core/point_cloud.h"
#include "perception/tracker.h"

namespace jointsim::perception {

/// Every point of `in` moved from the ego frame at its firing time into the ego frame its age
/// (CloudPoint::age_s) later, the ego driving at `ego_speed_mps` and `ego_yaw_rate_radps`
/// meanwhile; z, intensity and age unchanged. `out` is overwritten (capacity reused)
/// and must not be `in`. A cloud whose ages are all 0 (a lidar without motion distortion)
/// comes out unchanged. `lever_arm_m`: as EgoIncrement's.
void DeskewCloud(const core::PointCloud& in, double ego_speed_mps, double ego_yaw_rate_radps,
                 core::PointCloud& out, double lever_arm_m = 0.0);
/// The same for a piece of a cloud (one thread): out[i] for in[i]; the same bits as DeskewCloud
/// gives those points.
void DeskewPoints(std::span<const core::CloudPoint> in, double ego_speed_mps,
                  double ego_yaw_rate_radps, core::CloudPoint* out, double lever_arm_m = 0.0);

struct ObjectDeskewConfig {
  bool enabled = true;  ///< with de-skew on: the tracks' points are moved too
  /// A point is a track's when, moved by the track's velocity over its age, it falls within
  /// the track's box grown by this on every side (the box is the track's robust size; 0.3 m
  /// takes mirrors and L-shape jitter, and little of a kerb or a fence beside the car).
  double margin_m = 0.3;
  /// Tracks faster than this are moved: a vehicle pulling away from rest is skewed by its
  /// motion long before the tracker calls it moving (1 m/s), and parked cars' tracked speed
  /// stays below 0.1 m/s (the 5-minute drive's p90 0.072), so they are left alone.
  double min_speed_mps = 0.3;
};

/// Moves every point of a moving track (see ObjectDeskewConfig) by the track's velocity times
/// the point's age: to where that part of the vehicle is at the stamp. A point several tracks
/// claim is the one's whose box it lies deepest in (the smallest excess over its half length
/// or half width; the first in birth order of equals). Points of no track, and points of age 0,
/// are left alone.
void DeskewTrackedObjects(const std::vector<TrackMotion>& tracks, const ObjectDeskewConfig& config,
                          core::PointCloud& cloud);

/// DeskewTrackedObjects in pieces: made once for the tracks and a cloud whose points are at
/// most oldest_s old (OldestAge), then Apply on pieces of it (any threads, any pieces: the same
/// result as DeskewTrackedObjects on the whole).
class TrackDeskew {
 public:
  TrackDeskew(const std::vector<TrackMotion>& tracks, const ObjectDeskewConfig& config,
              float oldest_s);
  void Apply(std::span<core::CloudPoint> points) const;

 private:
  size_t Cell(double coordinate, double origin_m, double cells) const;

  std::vector<TrackMotion> tracks_;
  ObjectDeskewConfig config_;
  std::vector<double> reach_m_;                       ///< per track: its bounding circle's radius
  std::vector<Eigen::AlignedBox2d> sweeps_;           ///< per track: the box that circle sweeps
  Eigen::AlignedBox2d all_;                           ///< around every sweep
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  ///< the grid over all_ (see deskew.cpp)
  double inv_cell_ = 1.0, nx_ = 0.0, ny_ = 0.0;
  std::vector<uint16_t> grid_;  ///< per cell: a bit per track whose sweep meets it
};

/// The largest CloudPoint::age_s of a cloud (0 for none).
float OldestAge(const core::PointCloud& cloud);

}  // namespace jointsim::perception

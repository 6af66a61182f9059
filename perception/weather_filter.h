#pragma once
// Stage 0: removal of weather false returns (fog backscatter, rain drops) before the region of
// interest. A point is removed when it is
//   (1) near the sensor: horizontal range below max_range_m (false returns come from the first
//       few metres: fog peaks where the receiver takes in the beam, drops must be close to
//       fill enough of it), and
//   (2) dim: intensity below max_intensity (backscatter from droplets returns a fraction of a
//       percent of a white target's power: the 8-bit intensity reads 0), and
//   (3) isolated: fewer than min_neighbours other points within the dynamic radius
//       max(min_radius_m, radius_multiplier x r x azimuth_step_rad) -- DROR, the dynamic
//       radius outlier removal of Charron, Phillips and Waslander (CRV 2018), whose radius
//       grows with range as the beams' spacing does -- or, with require_bright_neighbour,
//       among dim neighbours only (dense fog's echoes form clumps that pass DROR).
// Why DROR and intensity together (as LIOR, Park et al., IEEE Access 2020, does for snow): a
// radius test alone cannot tell a sparse far object from clutter, which DROR's range-scaled
// radius solves, and an intensity test alone would delete the dim grazing faces of black cars
// and far ground; requiring both keeps every point that has dense neighbours or a real
// surface's intensity. Only the points that pass (1) and (2) are searched, so clear-weather
// frames cost one pass over the cloud.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/point_cloud.h"

namespace jointsim::perception {

struct WeatherFilterConfig {
  bool enabled = true;
  /// Horizontal, from the sensor; farther points are kept. 7 m holds the false returns: fog
  /// echoes peak at the receiver's overlap range (3 m) and lie within 4 m beyond it with
  /// probability 0.9985 (Gamma(2) x 0.45 m), and a drop must be this near to fill enough of
  /// the beam (a detectable drop at 7 m is 7 mm across: none in Marshall-Palmer rain).
  double max_range_m = 7.0;
  /// Candidates are dimmer than this; 1.5 / 255: the HDL-64E's 8-bit values 0 and 1.
  double max_intensity = 1.5 / 255.0;
  double radius_multiplier = 3.0;  ///< DROR's beta_d (Charron et al. use 3)
  double min_radius_m = 0.04;      ///< DROR's minimum search radius
  int min_neighbours = 3;          ///< DROR's k_min: fewer other points within the radius
  /// ... or none of them brighter than max_intensity: dense fog's echoes neighbour each other,
  /// and the clumps DROR alone leaves became tracks (a 5-minute town01 drive in V = 100 m fog:
  /// one such clump held the ego for 24 s). Costs real dim points within max_range_m in heavy
  /// rain (asphalt reads 0-1 there), which ground removal would drop anyway.
  bool require_bright_neighbour = true;
  double azimuth_step_rad = 0.00603;                        ///< set from lidar.columns
  Eigen::Vector2d sensor_xy_ego = Eigen::Vector2d::Zero();  ///< set from the lidar mount
};

/// Buffers kept between frames (a warmed-up filter does not allocate).
struct WeatherFilterWorkspace {
  std::vector<int32_t> cell_of;     ///< per input point: its grid cell, or -1 (far)
  std::vector<int32_t> cell_start;  ///< counting sort of the near points by cell
  std::vector<int32_t> cell_points;
  std::vector<int32_t> cursor;
  std::vector<uint8_t> cell_bright;    ///< per cell: 1 when a point in it is bright
  std::vector<uint8_t> bright_around;  ///< per cell: 1 when one of its 27 cells is bright
  std::vector<int32_t> bright_cells;   ///< the cells with a bright point
  std::vector<uint8_t> outlier;        ///< per input point: 1 when removed
};

/// Returns how many points it removed, with their input indices in `removed`. When that is
/// more than 0, out_ego is the cloud without them (input order kept); otherwise out_ego is
/// left empty and the input is the answer (clear-weather frames copy nothing).
size_t FilterWeather(const core::PointCloud& in_ego, const WeatherFilterConfig& config,
                     WeatherFilterWorkspace& workspace, core::PointCloud& out_ego,
                     std::vector<int32_t>& removed);

}  // namespace jointsim::perception

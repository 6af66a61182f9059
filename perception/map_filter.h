#pragma once
// Stage 5b: detections off the road dropped by the map — the HD-map region of interest of
// production lidar stacks (Apollo's "HDMap ROI filter", Autoware's object lanelet filter). A
// garden wall seen end-on or a hedge top over a wall 40 m away is, to a rule classifier, the
// size of a far car's side; the map says no car stands there. A detection is kept when its box
// centre lies within a lane's half width plus margin_m of the lane's centre line (connectors
// included, so junctions are covered). The area is a bitmap over the lanes' bounds, built once
// per map; a cell is set when any point of it may lie within reach (the test is conservative by
// half a cell's diagonal, so a box inside the reach is never dropped). Perception gets the
// lanes as plain centre lines and widths and the ego's pose in the map frame (localisation).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/pose2.h"
#include "perception/lshape.h"

namespace jointsim::perception {

struct MapFilterConfig {
  bool enabled = true;
  double margin_m = 2.0;  ///< beyond a lane's edge a detection's centre may lie (a car
                          ///< parked on the shoulder, a box fitted off its centre)
  double cell_m = 0.5;    ///< the bitmap's cell
};

/// One lane of the map: its centre line (world frame, at least two points) and width.
struct LaneStrip {
  std::vector<Eigen::Vector2d> centre;
  double width_m = 3.5;
};

class DrivableArea {
 public:
  /// The cells within each lane's half width plus `margin_m` of its centre line. Throws
  /// std::invalid_argument for cell_m <= 0, margin_m < 0, a lane narrower than 0 or a bitmap
  /// over 2^31 cells (a bigger cell_m fits it).
  DrivableArea(const std::vector<LaneStrip>& lanes, double margin_m, double cell_m);

  /// Whether a point (world frame) may lie within reach of a lane: always when it does, never
  /// when it is farther than half a cell's diagonal beyond.
  bool Contains(const Eigen::Vector2d& p_world) const;
  int64_t cells() const { return static_cast<int64_t>(cols_) * rows_; }
  int64_t set_cells() const;

 private:
  void Set(int64_t col, int64_t row) {
    const int64_t i = row * cols_ + col;
    bits_[static_cast<size_t>(i >> 6)] |= uint64_t{1} << (i & 63);
  }

  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  ///< the corner of cell (0, 0)
  double cell_m_ = 1.0;
  int64_t cols_ = 0, rows_ = 0;
  std::vector<uint64_t> bits_;
};

/// Keeps, in order, the boxes whose centre (`box`, ego frame) lies in `area` once moved into
/// the world by T_world_ego; returns how many were dropped.
int FilterByMap(const DrivableArea& area, const core::Pose2& T_world_ego,
                std::vector<BoxFit>& boxes);

}  // namespace jointsim::perception

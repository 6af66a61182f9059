#pragma once
// The per-frame overlay geometry of a SceneFrame, built on the CPU as coloured triangles in the
// world frame: stop lines in their light's colour, ground-truth boxes, perceived boxes, the
// velocity extensions (eq. 14), the blocking obstacle, the path and the collision-free path.

#include <vector>

#include "sim/render/primitives.h"
#include "sim/render/scene_frame.h"

namespace jointsim::sim {

/// Line widths (m) and what is drawn: the bird's-eye view sets widths from pixels, the chase
/// view lays bands on the road.
struct OverlayStyle {
  double box_width_m = 0.2;
  double extension_width_m = 0.2;
  double blocking_width_m = 0.4;
  double path_width_m = 0.4;
  double collision_free_width_m = 0.2;
  double path_outline_m = 0.0;  ///< a dark rim each side of the path, to part it from points
  double stop_line_width_m = 0.5;
  double z_m = 0.05;          ///< height of the bands
  bool truth_boxes = true;    ///< the chase view shows the vehicles' meshes instead
  bool signal_heads = false;  ///< a coloured cube above each stop line's right end
};

/// Widths of 2 px for boxes and 4 px for the path at this scale.
OverlayStyle BevOverlayStyle(double metres_per_pixel);
OverlayStyle ChaseOverlayStyle();

struct OverlayGeometry {
  std::vector<ColourVertex> under_points;      ///< drawn before the cloud: stop lines, signals
  std::vector<ColourVertex> over_points;       ///< drawn after it: boxes, extensions, paths
  std::vector<Eigen::Vector2d> scratch_world;  ///< BuildOverlay's working buffer
  void clear() {
    under_points.clear();
    over_points.clear();
  }
};

/// Overwrites `out` (capacity reused), in drawing order: stop lines; the blocking obstacle's
/// wide outline (yellow), ground-truth boxes (green), perceived boxes (red), velocity extensions
/// of the planner's obstacles (orange), a square at the path's first intersection (yellow), the
/// path (blue), the collision-free path (cyan, over the path).
void BuildOverlay(const SceneFrame& frame, const OverlayStyle& style, OverlayGeometry* out);

}  // namespace jointsim::sim

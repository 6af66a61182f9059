#pragma once
// Stage 4 (paper, "L-shape Fitting"): search-based rectangle fitting of Zhang et al. 2017,
// "Efficient L-Shape Fitting for Vehicle Detection Using Laser Scanners" (IEEE IV), run on the
// BEV convex hull of a cluster. Boxes of partly seen vehicles are completed to a vehicle's
// minimum size away from the sensor, so that the corner the sensor saw stays where it was.

#include <Eigen/Core>
#include <vector>

#include "core/oriented_box.h"
#include "perception/convex_hull.h"
#include "perception/preprocess.h"

namespace jointsim::perception {

enum class LShapeCriterion {
  kVariance,   ///< Zhang et al. 2017, Algorithm 4: -(var(E1) + var(E2))
  kCloseness,  ///< Zhang et al. 2017, Algorithm 3: sum of 1 / max(d, d0)
};

struct LShapeConfig {
  /// Closeness: on lidar clusters of the simulated town it finds the body's edges best (mean
  /// orientation error within 20 m 1.2 deg against 7.9 deg for the variance criterion).
  LShapeCriterion criterion = LShapeCriterion::kCloseness;
  bool use_convex_hull = true;  ///< score only the points on the hull (the paper's speed-up)
  /// The heading is searched on the points at most this high (ego frame, ground near z = 0):
  /// the body below the belt line and the wing mirrors shows its edges, while the hood, windows
  /// and roof, seen from the roof-mounted sensor, fill an area whose outline (tapered bumpers,
  /// narrower glasshouse) pulls the heading off, and a mirror sticking out 10 cm beyond the side
  /// turns it by 2 deg. A cluster seen over another vehicle (no low points) uses its lowest
  /// heading_min_depth_m; one with fewer than heading_min_points such points uses all.
  double heading_max_z_m = 0.9;
  double heading_min_depth_m = 0.2;
  int heading_min_points = 8;
  /// Points within this distance inside the hull's boundary count as on it. The bare vertices
  /// of a noisy edge are few (O(log n)) and bias the heading; a band of a few noise widths
  /// keeps the visible edges and still drops the roof and the interior.
  double hull_band_m = 0.08;
  double coarse_step_deg = 3.0;  ///< search over [0, 90) deg in these steps ...
  double fine_step_deg = 0.2;    ///< ... then +- one coarse step around the best in these
  int max_scored_points = 128;   ///< more band points are thinned by an even stride (the
                                 ///< town clusters: no loss from 256)
  double closeness_d0_m = 0.05;  ///< Zhang et al.'s d0 (0.01 there); ~2.5 noise widths here
  /// After the search, the band points within this distance of the edge they are nearer to fit
  /// two perpendicular lines by least squares (0: no refinement) ...
  double refine_band_m = 0.10;
  double refine_max_step_deg = 3.0;  ///< ... which may turn the heading this far at most (the
                                     ///< closeness score is flat within atan(d0 / edge length))
  Eigen::Vector2d sensor_xy_ego = Eigen::Vector2d::Zero();  ///< lidar position in BEV
  // Partly seen vehicles are completed to at least a typical car's size (the town's cars are
  // 4.26-5.30 m x 1.79-2.00 m): on the town's clouds this raises the mean IoU of the boxes of
  // single clusters within 20 m from 0.78 (4.0 m x 1.7 m) to 0.87. Sides seen shorter are
  // completed too: keeping a side longer than 3 m as seen gives 0.86 (many are partly hidden).
  double min_length_m = 4.8;
  double min_width_m = 1.9;
  /// A cluster whose sides are both at most this long (the truck's 2.4 m with its mirrors, and
  /// a car's end with its hood or trunk) is a vehicle seen end-on: its length runs along the
  /// line of sight.
  double end_on_max_length_m = 3.0;
};

struct BoxFit {
  core::OrientedBox observed;  ///< the fitted rectangle (length >= width), yaw in (-pi/2, pi/2]
  core::OrientedBox box;       ///< completed to the vehicle's minimum size (seen corner kept)
  Eigen::Vector2d seen_corner = Eigen::Vector2d::Zero();  ///< corner nearest the sensor
  double z_min_m = 0.0;
  double z_max_m = 0.0;
  int num_points = 0;
  int num_hull_points = 0;   ///< points the heading search ran on (the hull band)
  double heading_deg = 0.0;  ///< the searched angle theta of Zhang et al., in [0, 90)
  bool occluded = false;     ///< seen over a nearer vehicle (set by the classifier): only its
                             ///< upper part shows, so seen_corner is no corner of the vehicle
  int cluster = -1;          ///< the cluster it was fitted to (set by the pipeline)
  bool cut_right = false;    ///< a nearer object hides the vehicle beyond the seen part's
  bool cut_left = false;     ///< clockwise / anticlockwise end (set by the pipeline,
                             ///< silhouette.h): the box is short there
};

/// Buffers kept by the caller between clusters and frames.
struct LShapeWorkspace {
  Points2d bev;
  Points2d low;  ///< the points that choose the heading
  Points2d hull;
  Points2d band;
  Points2d scored;
  std::vector<double> c1, c2;
};

/// Best rectangle heading theta (rad, in [0, pi/2)) of BEV points, by the configured criterion.
double SearchHeading(const Points2d& points, const LShapeConfig& config, LShapeWorkspace& ws);

/// theta refined by least squares: the points near the edges of the rectangle at theta fit two
/// perpendicular lines with one direction (the smaller eigenvector of their summed scatter, one
/// edge's turned a quarter); in [0, pi/2), or theta when the step exceeds refine_max_step_deg.
double RefineHeading(const Points2d& points, double theta, const LShapeConfig& config,
                     LShapeWorkspace& ws);

/// Fits the box of the cluster points[indices[begin..end)].
BoxFit FitLShape(const Points3f& points, const int32_t* indices, int count,
                 const LShapeConfig& config, LShapeWorkspace& workspace);

/// Grows `box` to length_m x width_m keeping `corner` fixed; the box grows towards its own
/// centre, or away from the sensor along an axis where it has no extent.
core::OrientedBox AnchorBoxAtCorner(const core::OrientedBox& box, const Eigen::Vector2d& corner,
                                    double length_m, double width_m,
                                    const Eigen::Vector2d& sensor_xy);

}  // namespace jointsim::perception

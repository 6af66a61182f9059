#pragma once
// Stage 2 (paper, "Ground Segmentation"): RANSAC plane fitting separates the ground from the
// vehicle candidates. Seeded by a counter-based generator keyed by the frame index, with a
// bounded number of iterations and a limit on the plane's tilt from the vertical.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "perception/preprocess.h"

namespace jointsim::perception {

struct GroundConfig {
  int max_iterations = 60;            ///< RANSAC hypotheses per frame (bounded time)
  double inlier_distance_m = 0.20;    ///< band around the plane counted as ground
  double refine_distance_m = 0.08;    ///< tighter band for the final least-squares fit
  double max_normal_tilt_deg = 10.0;  ///< hypotheses steeper than this are not ground
  /// Only points this low (ego frame, ground near z = 0) are sampled: walls and car sides
  /// cannot win the vote, and each hypothesis is cheaper.
  double candidate_max_z_m = 0.6;
  int score_sample_size = 2048;  ///< hypotheses are scored on this many candidates
  uint64_t seed = 0;             ///< mixed with RandomPurpose::kPerception and the frame index
};

struct GroundPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, pointing up (n.z > 0)
  double offset_m = 0.0;                              ///< plane: normal . p + offset_m = 0
  bool found = false;  ///< false: fell back to the ego frame's z = 0 plane
  int inliers = 0;     ///< points within inlier_distance_m (all points)
  int iterations = 0;  ///< hypotheses drawn

  double SignedDistance(const Eigen::Vector3f& p) const {
    return normal.dot(p.cast<double>()) + offset_m;
  }
  double TiltDeg() const;
};

/// Buffers kept by the caller between frames.
struct GroundWorkspace {
  std::vector<int32_t> candidates;
  std::vector<Eigen::Vector3f> score_points;  ///< the score sample's points, contiguous
  std::vector<int32_t> in_band;               ///< candidates within a refinement band
  std::vector<std::vector<int32_t>> parts;
  struct Hypothesis {
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double offset_m = 0.0;
    int score = -1;  ///< -1: degenerate sample, too steep, or beaten (scoring stopped early)
  };
  std::vector<Hypothesis> hypotheses;
  std::vector<int32_t> chunk_inliers;
};

/// Fits the ground plane to points_ego (RANSAC, then least squares on the inliers). The
/// hypotheses are scored and the points filtered in parallel (the caller's TBB arena); the
/// sums run in input order, so the plane is the same on any number of threads.
GroundPlane FitGroundPlane(const Points3f& points_ego, const GroundConfig& config,
                           uint64_t frame_index, GroundWorkspace& workspace);

/// out_non_ground becomes the points higher than inlier_distance_m above the plane, in input
/// order (points far below it are noise and are dropped too); filtered in parallel, `parts`
/// holding the chunks' results between calls.
void RemoveGround(const Points3f& points_ego, const GroundPlane& plane, const GroundConfig& config,
                  Points3f& out_non_ground, std::vector<Points3f>& parts);
void RemoveGround(const Points3f& points_ego, const GroundPlane& plane, const GroundConfig& config,
                  Points3f& out_non_ground);

}  // namespace jointsim::perception

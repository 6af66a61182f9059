#include "perception/ground.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/pose2.h"
#include "core/random.h"

namespace jointsim::perception {

double GroundPlane::TiltDeg() const {
  return std::acos(std::clamp(normal.z(), -1.0, 1.0)) * 180.0 / core::kPi;
}

namespace {

// Least-squares plane through the points within distance_m of plane: the centroid and the
// eigenvector of the smallest eigenvalue of their scatter matrix.
bool RefinePlane(const Points3f& points, const std::vector<int32_t>& candidates, double distance_m,
                 GroundPlane& plane) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int count = 0;
  for (const int32_t i : candidates) {
    const Eigen::Vector3f& p = points[static_cast<size_t>(i)];
    if (std::abs(plane.SignedDistance(p)) > distance_m) continue;
    const Eigen::Vector3d q = p.cast<double>();
    sum += q;
    outer += q * q.transpose();
    ++count;
  }
  if (count < 3) return false;
  const Eigen::Vector3d centroid = sum / count;
  const Eigen::Matrix3d scatter = outer / count - centroid * centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Vector3d normal = solver.eigenvectors().col(0);  // eigenvalues ascending
  if (normal.z() < 0.0) normal = -normal;
  plane.normal = normal.normalized();
  plane.offset_m = -plane.normal.dot(centroid);
  return true;
}

}  // namespace

GroundPlane FitGroundPlane(const Points3f& points_ego, const GroundConfig& config,
                           uint64_t frame_index, GroundWorkspace& workspace) {
  GroundPlane best;  // fallback: z = 0, the ego frame's ground
  auto& candidates = workspace.candidates;
  candidates.clear();
  for (size_t i = 0; i < points_ego.size(); ++i) {
    if (points_ego[i].z() <= config.candidate_max_z_m) {
      candidates.push_back(static_cast<int32_t>(i));
    }
  }
  if (candidates.size() < 3) return best;

  // Score on an evenly strided subset: the same points for every hypothesis.
  auto& sample = workspace.score_sample;
  sample.clear();
  const size_t stride =
      std::max<size_t>(1, candidates.size() / static_cast<size_t>(config.score_sample_size));
  for (size_t k = 0; k < candidates.size(); k += stride) sample.push_back(candidates[k]);

  const core::CounterRng rng(config.seed, core::RandomPurpose::kPerception, frame_index);
  const double min_normal_z = std::cos(config.max_normal_tilt_deg * core::kPi / 180.0);
  const auto n = static_cast<uint32_t>(candidates.size());
  int best_score = -1;
  for (int it = 0; it < config.max_iterations; ++it) {
    const auto counter = static_cast<uint64_t>(3 * it);
    const Eigen::Vector3d a =
        points_ego[static_cast<size_t>(candidates[rng.Below(counter, n)])].cast<double>();
    const Eigen::Vector3d b =
        points_ego[static_cast<size_t>(candidates[rng.Below(counter + 1, n)])].cast<double>();
    const Eigen::Vector3d c =
        points_ego[static_cast<size_t>(candidates[rng.Below(counter + 2, n)])].cast<double>();
    ++best.iterations;
    Eigen::Vector3d normal = (b - a).cross(c - a);
    const double norm = normal.norm();
    if (norm < 1e-6) continue;  // repeated or collinear sample
    normal /= norm;
    if (normal.z() < 0.0) normal = -normal;
    if (normal.z() < min_normal_z) continue;  // the plane-normal limit
    const double offset = -normal.dot(a);
    int score = 0;
    for (const int32_t i : sample) {
      const double d = normal.dot(points_ego[static_cast<size_t>(i)].cast<double>()) + offset;
      score += std::abs(d) <= config.inlier_distance_m ? 1 : 0;
    }
    if (score > best_score) {  // strict: the first best hypothesis wins, deterministically
      best_score = score;
      best.normal = normal;
      best.offset_m = offset;
      best.found = true;
    }
  }
  if (!best.found) return best;

  // Least squares on the inliers, then once more in a tighter band.
  RefinePlane(points_ego, candidates, config.inlier_distance_m, best);
  RefinePlane(points_ego, candidates, config.refine_distance_m, best);
  if (best.normal.z() < min_normal_z) {  // refinement must respect the limit too
    const int iterations = best.iterations;
    best = GroundPlane{};
    best.iterations = iterations;
    return best;
  }
  for (const Eigen::Vector3f& p : points_ego) {
    best.inliers += std::abs(best.SignedDistance(p)) <= config.inlier_distance_m ? 1 : 0;
  }
  return best;
}

void RemoveGround(const Points3f& points_ego, const GroundPlane& plane, const GroundConfig& config,
                  Points3f& out_non_ground) {
  out_non_ground.clear();
  for (const Eigen::Vector3f& p : points_ego) {
    if (plane.SignedDistance(p) > config.inlier_distance_m) out_non_ground.push_back(p);
  }
}

}  // namespace jointsim::perception

#include "perception/ground.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/pose2.h"
#include "core/random.h"
#include "perception/parallel.h"

namespace jointsim::perception {

double GroundPlane::TiltDeg() const {
  return std::acos(std::clamp(normal.z(), -1.0, 1.0)) * 180.0 / core::kPi;
}

namespace {

constexpr size_t kChunk = 4096;         ///< points per parallel chunk (never the thread count)
constexpr size_t kHypothesisChunk = 4;  ///< RANSAC hypotheses per parallel task

// Least-squares plane through the candidates within distance_m of plane: the centroid and the
// eigenvector of the smallest eigenvalue of their scatter matrix. The band is found in
// parallel, the sums run serially in input order, in registers (the six distinct entries of the
// symmetric outer product: the same additions as the full matrix, in the same order).
bool RefinePlane(const Points3f& points, double distance_m, GroundWorkspace& ws,
                 GroundPlane& plane) {
  const std::vector<int32_t>& candidates = ws.candidates;
  CollectInOrder(
      candidates.size(), kChunk, ws.parts, ws.in_band,
      [&](size_t begin, size_t end, std::vector<int32_t>& part) {
        for (size_t k = begin; k < end; ++k) {
          const int32_t i = candidates[k];
          if (std::abs(plane.SignedDistance(points[static_cast<size_t>(i)])) <= distance_m)
            part.push_back(i);
        }
      });
  const auto count = static_cast<int>(ws.in_band.size());
  if (count < 3) return false;
  double sx = 0.0, sy = 0.0, sz = 0.0;
  double xx = 0.0, xy = 0.0, xz = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;
  for (const int32_t i : ws.in_band) {
    const Eigen::Vector3f& p = points[static_cast<size_t>(i)];
    const double x = p.x(), y = p.y(), z = p.z();
    sx += x;
    sy += y;
    sz += z;
    xx += x * x;
    xy += x * y;
    xz += x * z;
    yy += y * y;
    yz += y * z;
    zz += z * z;
  }
  const Eigen::Vector3d sum(sx, sy, sz);
  Eigen::Matrix3d outer;
  outer << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  const Eigen::Vector3d centroid = sum / count;
  const Eigen::Matrix3d scatter = outer / count - centroid * centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Vector3d normal = solver.eigenvectors().col(0);  // eigenvalues ascending
  if (normal.z() < 0.0) normal = -normal;
  plane.normal = normal.normalized();
  plane.offset_m = -plane.normal.dot(centroid);
  return true;
}

// Hypothesis `it`: the plane through three candidates drawn by the frame's generator, scored on
// the sample (score -1 when the sample is degenerate or the plane too steep). Scoring stops,
// with score -1, once the hypothesis can no longer reach `best`, the best score completed so
// far by any hypothesis: it cannot be the winner then, because a strictly better one exists.
// The winners (every hypothesis with the highest score) always complete, so the chosen plane
// does not depend on which hypotheses other threads had finished.
GroundWorkspace::Hypothesis Hypothesise(const Points3f& points, const GroundConfig& config,
                                        const core::CounterRng& rng, int it, double min_normal_z,
                                        const GroundWorkspace& ws, const std::atomic<int>& best) {
  GroundWorkspace::Hypothesis h;
  const std::vector<int32_t>& candidates = ws.candidates;
  const auto n = static_cast<uint32_t>(candidates.size());
  const auto counter = static_cast<uint64_t>(3 * it);
  const auto draw = [&](uint64_t k) {
    return points[static_cast<size_t>(candidates[rng.Below(counter + k, n)])].cast<double>();
  };
  const Eigen::Vector3d a = draw(0), b = draw(1), c = draw(2);
  Eigen::Vector3d normal = (b - a).cross(c - a);
  const double norm = normal.norm();
  if (norm < 1e-6) return h;  // repeated or collinear sample
  normal /= norm;
  if (normal.z() < 0.0) normal = -normal;
  if (normal.z() < min_normal_z) return h;  // the plane-normal limit
  h.normal = normal;
  h.offset_m = -normal.dot(a);
  constexpr size_t kCheckEvery = 128;
  const size_t sample = ws.score_points.size();
  int score = 0;
  for (size_t k = 0; k < sample; ++k) {
    const double d = normal.dot(ws.score_points[k].cast<double>()) + h.offset_m;
    score += std::abs(d) <= config.inlier_distance_m ? 1 : 0;
    if (k % kCheckEvery == kCheckEvery - 1 &&
        score + static_cast<int>(sample - 1 - k) < best.load(std::memory_order_relaxed)) {
      return h;  // beaten
    }
  }
  h.score = score;
  return h;
}

}  // namespace

GroundPlane FitGroundPlane(const Points3f& points_ego, const GroundConfig& config,
                           uint64_t frame_index, GroundWorkspace& workspace) {
  GroundPlane best;  // fallback: z = 0, the ego frame's ground
  auto& candidates = workspace.candidates;
  CollectInOrder(points_ego.size(), kChunk, workspace.parts, candidates,
                 [&](size_t begin, size_t end, std::vector<int32_t>& part) {
                   for (size_t i = begin; i < end; ++i)
                     if (points_ego[i].z() <= config.candidate_max_z_m)
                       part.push_back(static_cast<int32_t>(i));
                 });
  if (candidates.size() < 3) return best;

  // Score on an evenly strided subset: the same points for every hypothesis, copied together.
  auto& sample = workspace.score_points;
  sample.clear();
  const size_t stride =
      std::max<size_t>(1, candidates.size() / static_cast<size_t>(config.score_sample_size));
  for (size_t k = 0; k < candidates.size(); k += stride)
    sample.push_back(points_ego[static_cast<size_t>(candidates[k])]);

  const core::CounterRng rng(config.seed, core::RandomPurpose::kPerception, frame_index);
  const double min_normal_z = std::cos(config.max_normal_tilt_deg * core::kPi / 180.0);
  const auto iterations = static_cast<size_t>(std::max(config.max_iterations, 0));
  workspace.hypotheses.resize(iterations);
  std::atomic<int> best_completed{-1};
  ForEachChunk(iterations, kHypothesisChunk, [&](size_t, size_t begin, size_t end) {
    for (size_t it = begin; it < end; ++it) {
      const GroundWorkspace::Hypothesis h = Hypothesise(
          points_ego, config, rng, static_cast<int>(it), min_normal_z, workspace, best_completed);
      workspace.hypotheses[it] = h;
      int known = best_completed.load(std::memory_order_relaxed);
      while (h.score > known &&
             !best_completed.compare_exchange_weak(known, h.score, std::memory_order_relaxed)) {
      }
    }
  });
  int best_score = -1;
  for (const GroundWorkspace::Hypothesis& h : workspace.hypotheses) {
    ++best.iterations;
    if (h.score > best_score) {  // strict: the first best hypothesis wins, deterministically
      best_score = h.score;
      best.normal = h.normal;
      best.offset_m = h.offset_m;
      best.found = true;
    }
  }
  if (!best.found) return best;

  // Least squares on the inliers, then once more in a tighter band.
  RefinePlane(points_ego, config.inlier_distance_m, workspace, best);
  RefinePlane(points_ego, config.refine_distance_m, workspace, best);
  if (best.normal.z() < min_normal_z) {  // refinement must respect the limit too
    const int drawn = best.iterations;
    best = GroundPlane{};
    best.iterations = drawn;
    return best;
  }
  const size_t chunks = (points_ego.size() + kChunk - 1) / kChunk;
  workspace.chunk_inliers.assign(chunks, 0);
  ForEachChunk(points_ego.size(), kChunk, [&](size_t c, size_t begin, size_t end) {
    int inliers = 0;
    for (size_t i = begin; i < end; ++i)
      inliers += std::abs(best.SignedDistance(points_ego[i])) <= config.inlier_distance_m ? 1 : 0;
    workspace.chunk_inliers[c] = inliers;
  });
  for (const int inliers : workspace.chunk_inliers) best.inliers += inliers;
  return best;
}

void RemoveGround(const Points3f& points_ego, const GroundPlane& plane, const GroundConfig& config,
                  Points3f& out_non_ground, std::vector<Points3f>& parts) {
  CollectInOrder(points_ego.size(), kChunk, parts, out_non_ground,
                 [&](size_t begin, size_t end, Points3f& part) {
                   for (size_t i = begin; i < end; ++i)
                     if (plane.SignedDistance(points_ego[i]) > config.inlier_distance_m)
                       part.push_back(points_ego[i]);
                 });
}

void RemoveGround(const Points3f& points_ego, const GroundPlane& plane, const GroundConfig& config,
                  Points3f& out_non_ground) {
  std::vector<Points3f> parts;
  RemoveGround(points_ego, plane, config, out_non_ground, parts);
}

}  // namespace jointsim::perception

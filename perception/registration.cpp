#include "perception/registration.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "perception/bucket_sort.h"

namespace jointsim::perception {

namespace {

// A uniform grid over a few hundred points: cells of `cell_m` over their bounding box with one
// empty cell around it, the points counting-sorted by cell. A query reads the 3 x 3 cells
// about its own (clamped into the grid), so neighbours within cell_m are never missed.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector2d>& points, double cell_m,
            RegistrationWorkspace& workspace)
      : inv_cell_(1.0 / cell_m), ws_(workspace) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector2d hi = -lo;
    for (const Eigen::Vector2d& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    origin_ = lo - Eigen::Vector2d::Constant(cell_m);
    nx_ = static_cast<int>((hi.x() - origin_.x()) * inv_cell_) + 2;
    ny_ = static_cast<int>((hi.y() - origin_.y()) * inv_cell_) + 2;
    ws_.cell_of.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) ws_.cell_of[i] = CellOf(points[i]);
    BucketByKey(ws_.cell_of, static_cast<size_t>(nx_ * ny_), ws_.cell_start, ws_.cell_points,
                ws_.cell_cursor);
  }

  /// Calls visit(index) for every point in the 3 x 3 cells about p, in cell then input order.
  template <typename Visit>
  void ForNear(const Eigen::Vector2d& p, Visit&& visit) const {
    const int cx = std::clamp(static_cast<int>((p.x() - origin_.x()) * inv_cell_), 1, nx_ - 2);
    const int cy = std::clamp(static_cast<int>((p.y() - origin_.y()) * inv_cell_), 1, ny_ - 2);
    for (int y = cy - 1; y <= cy + 1; ++y) {
      for (int x = cx - 1; x <= cx + 1; ++x) {
        const auto c = static_cast<size_t>(y * nx_ + x);
        for (int32_t k = ws_.cell_start[c]; k < ws_.cell_start[c + 1]; ++k)
          visit(ws_.cell_points[static_cast<size_t>(k)]);
      }
    }
  }

 private:
  int CellOf(const Eigen::Vector2d& p) const {
    const int x = std::clamp(static_cast<int>((p.x() - origin_.x()) * inv_cell_), 0, nx_ - 1);
    const int y = std::clamp(static_cast<int>((p.y() - origin_.y()) * inv_cell_), 0, ny_ - 1);
    return y * nx_ + x;
  }

  double inv_cell_;
  RegistrationWorkspace& ws_;
  Eigen::Vector2d origin_;
  int nx_ = 0, ny_ = 0;
};

}  // namespace

void ExtractOutline(std::span<const Eigen::Vector3f> points, const int32_t* indices, int count,
                    const GroundPlane& ground, const RegistrationConfig& config,
                    RegistrationWorkspace& workspace, Outline& out) {
  out.clear();
  std::vector<Eigen::Vector2d>& band = workspace.band;
  band.clear();
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3f& p = points[static_cast<size_t>(indices[k])];
    const double height = ground.SignedDistance(p);
    if (height >= config.bottom_m && height <= config.top_m) band.emplace_back(p.x(), p.y());
  }
  if (band.size() < 3) return;
  const PointGrid grid(band, config.normal_radius_m, workspace);
  const double r2 = config.normal_radius_m * config.normal_radius_m;
  for (const Eigen::Vector2d& p : band) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
    int n = 0;
    grid.ForNear(p, [&](int32_t j) {
      const Eigen::Vector2d d = band[static_cast<size_t>(j)] - p;
      if (d.squaredNorm() > r2) return;
      sum += d;
      outer += d * d.transpose();
      ++n;
    });
    if (n < 3) continue;
    const Eigen::Vector2d mean = sum / n;
    const Eigen::Matrix2d scatter = outer / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
    const double l_max = solver.eigenvalues()(1);
    if (!(l_max > 0.0) || 1.0 - solver.eigenvalues()(0) / l_max < config.min_linearity) continue;
    out.points.push_back(p);
    out.normals.push_back(solver.eigenvectors().col(0).normalized());
  }
}

Registration RegisterOutlines(std::span<const Eigen::Vector2d> previous, const Outline& current,
                              const Eigen::Vector2d& initial, const RegistrationConfig& config,
                              RegistrationWorkspace& workspace) {
  Registration result;
  result.translation = initial;
  if (previous.empty() || current.points.size() < 3) return result;
  const PointGrid grid(current.points, config.max_pair_m, workspace);
  const double max2 = config.max_pair_m * config.max_pair_m;
  for (int iteration = 0; iteration < config.iterations; ++iteration) {
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    int pairs = 0;
    for (const Eigen::Vector2d& q : previous) {
      const Eigen::Vector2d moved = q + result.translation;
      int32_t best = -1;
      double best2 = max2;
      grid.ForNear(moved, [&](int32_t j) {
        const double d2 = (current.points[static_cast<size_t>(j)] - moved).squaredNorm();
        if (d2 < best2) {  // strict: ties keep the first in the grid's fixed order
          best2 = d2;
          best = j;
        }
      });
      if (best < 0) continue;
      const Eigen::Vector2d& n = current.normals[static_cast<size_t>(best)];
      if (std::abs(n.dot(current.points[static_cast<size_t>(best)] - moved)) >
          config.max_residual_m)
        continue;
      const Eigen::Matrix2d nn = n * n.transpose();
      A += nn;
      b += nn * (current.points[static_cast<size_t>(best)] - q);
      ++pairs;
    }
    result.pairs = pairs;
    if (pairs < config.min_pairs) {
      result.ok = false;
      result.translation = initial;
      return result;
    }
    const double prior = config.prior_weight;
    const Eigen::Vector2d t =
        (A + prior * Eigen::Matrix2d::Identity()).inverse() * (b + prior * initial);
    result.information = A / pairs;
    const bool settled = (t - result.translation).squaredNorm() < 1e-8;
    result.translation = t;
    result.ok = true;
    if (settled) break;
  }
  return result;
}

}  // namespace jointsim::perception

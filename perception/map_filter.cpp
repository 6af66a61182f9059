#include "perception/map_filter.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/polyline.h"

namespace jointsim::perception {
namespace {

constexpr int64_t kMaxCells = int64_t{1} << 31;

}  // namespace

DrivableArea::DrivableArea(const std::vector<LaneStrip>& lanes, double margin_m, double cell_m)
    : cell_m_(cell_m) {
  if (!(cell_m > 0.0))
    throw std::invalid_argument("map_filter.cell_m = " + std::to_string(cell_m) + ", must be > 0");
  if (!(margin_m >= 0.0)) {
    throw std::invalid_argument("map_filter.margin_m = " + std::to_string(margin_m) +
                                ", must be >= 0");
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  double max_reach = 0.0;
  for (const LaneStrip& lane : lanes) {
    if (!(lane.width_m >= 0.0))
      throw std::invalid_argument("map_filter: a lane of width " + std::to_string(lane.width_m) +
                                  " m (must be >= 0)");
    max_reach = std::max(max_reach, 0.5 * lane.width_m + margin_m);
    for (const Eigen::Vector2d& p : lane.centre) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (!(lo.x() <= hi.x())) return;  // no lanes: nothing is drivable
  origin_ = lo - Eigen::Vector2d::Constant(max_reach + cell_m);
  const Eigen::Vector2d extent = hi - lo + Eigen::Vector2d::Constant(2.0 * (max_reach + cell_m));
  cols_ = static_cast<int64_t>(std::ceil(extent.x() / cell_m));
  rows_ = static_cast<int64_t>(std::ceil(extent.y() / cell_m));
  if (cols_ > kMaxCells / std::max<int64_t>(rows_, 1)) {
    throw std::invalid_argument("map_filter.cell_m = " + std::to_string(cell_m) +
                                " m: the map's lanes would span " + std::to_string(cols_) + " x " +
                                std::to_string(rows_) + " cells (at most 2^31); raise it");
  }
  bits_.assign(static_cast<size_t>((cols_ * rows_ + 63) / 64), 0);
  const double half_diagonal = 0.5 * std::sqrt(2.0) * cell_m;
  for (const LaneStrip& lane : lanes) {
    const double reach = 0.5 * lane.width_m + margin_m;
    for (size_t k = 0; k + 1 < lane.centre.size(); ++k) {
      const Eigen::Vector2d& a = lane.centre[k];
      const Eigen::Vector2d& b = lane.centre[k + 1];
      const Eigen::Vector2d seg_lo = a.cwiseMin(b) - Eigen::Vector2d::Constant(reach);
      const Eigen::Vector2d seg_hi = a.cwiseMax(b) + Eigen::Vector2d::Constant(reach);
      const auto c0 = static_cast<int64_t>(std::floor((seg_lo.x() - origin_.x()) / cell_m));
      const auto c1 = static_cast<int64_t>(std::floor((seg_hi.x() - origin_.x()) / cell_m));
      const auto r0 = static_cast<int64_t>(std::floor((seg_lo.y() - origin_.y()) / cell_m));
      const auto r1 = static_cast<int64_t>(std::floor((seg_hi.y() - origin_.y()) / cell_m));
      for (int64_t row = std::max<int64_t>(r0, 0); row <= std::min(r1, rows_ - 1); ++row) {
        for (int64_t col = std::max<int64_t>(c0, 0); col <= std::min(c1, cols_ - 1); ++col) {
          const Eigen::Vector2d centre =
              origin_ + cell_m * Eigen::Vector2d(static_cast<double>(col) + 0.5,
                                                 static_cast<double>(row) + 0.5);
          if (core::PointSegmentDistance(centre, a, b) <= reach + half_diagonal) Set(col, row);
        }
      }
    }
  }
}

bool DrivableArea::Contains(const Eigen::Vector2d& p_world) const {
  const double u = (p_world.x() - origin_.x()) / cell_m_;
  const double v = (p_world.y() - origin_.y()) / cell_m_;
  if (!(u >= 0.0 && v >= 0.0 && u < static_cast<double>(cols_) && v < static_cast<double>(rows_)))
    return false;
  const int64_t i = static_cast<int64_t>(v) * cols_ + static_cast<int64_t>(u);
  return (bits_[static_cast<size_t>(i >> 6)] >> (i & 63)) & 1u;
}

int64_t DrivableArea::set_cells() const {
  int64_t n = 0;
  for (const uint64_t word : bits_) n += std::popcount(word);
  return n;
}

int FilterByMap(const DrivableArea& area, const core::Pose2& T_world_ego,
                std::vector<BoxFit>& boxes) {
  const size_t before = boxes.size();
  std::erase_if(boxes,
                [&](const BoxFit& fit) { return !area.Contains(T_world_ego * fit.box.centre); });
  return static_cast<int>(before - boxes.size());
}

}  // namespace jointsim::perception

#include "perception/deskew.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/pose2.h"
#include "perception/ego_motion.h"
#include "perception/parallel.h"

namespace jointsim::perception {

namespace {

constexpr size_t kChunk = 8192;     ///< points per parallel chunk (never the thread count)
constexpr double kGridCells = 128;  ///< cells along the longer side of the moving tracks' grid

}  // namespace

void DeskewPoints(std::span<const core::CloudPoint> in, double ego_speed_mps,
                  double ego_yaw_rate_radps, core::CloudPoint* out, double lever_arm_m) {
  // A column's points share one age and arrive together: the transform is recomputed only when
  // the age changes (once per column, ~1000 times a revolution instead of once per point). The
  // piece starts from the identity: the transform is a function of the age alone, so every
  // point gets the same bits however the cloud is cut into pieces.
  float age_s = 0.0f;
  double c = 1.0, s = 0.0, tx = 0.0, ty = 0.0;  // T_end_fired, the identity for age 0
  for (size_t i = 0; i < in.size(); ++i) {
    const core::CloudPoint& p = in[i];
    if (p.age_s != age_s) {
      age_s = p.age_s;
      // T_fired_end: the ego frame at the stamp seen from the frame the point was fired in.
      const core::Pose2 T_end_fired =
          EgoIncrement(ego_speed_mps, ego_yaw_rate_radps, static_cast<double>(age_s), lever_arm_m)
              .inverse();
      c = std::cos(T_end_fired.yaw_rad);
      s = std::sin(T_end_fired.yaw_rad);
      tx = T_end_fired.x_m;
      ty = T_end_fired.y_m;
    }
    const double x = p.x_m, y = p.y_m;
    out[i] = {static_cast<float>(tx + c * x - s * y), static_cast<float>(ty + s * x + c * y), p.z_m,
              p.intensity, p.age_s};
  }
}

void DeskewCloud(const core::PointCloud& in, double ego_speed_mps, double ego_yaw_rate_radps,
                 core::PointCloud& out, double lever_arm_m) {
  out.resize(in.size());
  ForEachChunk(in.size(), kChunk, [&](size_t, size_t begin, size_t end) {
    DeskewPoints(std::span<const core::CloudPoint>(in).subspan(begin, end - begin), ego_speed_mps,
                 ego_yaw_rate_radps, out.data() + begin, lever_arm_m);
  });
}

TrackDeskew::TrackDeskew(const std::vector<TrackMotion>& tracks, const ObjectDeskewConfig& config,
                         float oldest_s)
    : tracks_(tracks), config_(config) {
  if (tracks.empty()) return;
  // A bounding circle per track first: most points are far from every moving car. Before it,
  // the box that circle sweeps over the cloud's ages (its centre back along the velocity, to
  // the oldest point's age), and the box around all of them: a point outside a box cannot pass
  // the circle's test (a millimetre's margin), so the test is skipped.
  for (const TrackMotion& t : tracks) {
    reach_m_.push_back(0.5 * std::hypot(t.box.length_m, t.box.width_m) + config.margin_m);
    const Eigen::Vector2d pad = Eigen::Vector2d::Constant(reach_m_.back() + 1e-3);
    Eigen::AlignedBox2d sweep(t.box.centre);
    sweep.extend(t.box.centre - t.velocity_mps * static_cast<double>(oldest_s));
    sweep = Eigen::AlignedBox2d(sweep.min() - pad, sweep.max() + pad);
    sweeps_.push_back(sweep);
    all_.extend(sweep);
  }
  // Then a coarse grid over the box around all, with a ring of empty cells outside it: each
  // cell holds a bit for every track whose sweep it meets (bit 15 for the 16th track and all
  // after it), so a point tests only those tracks, and most points only look up their cell
  // (clamped into the grid, so without a branch). A point in a sweep lies in a cell marked for
  // it (the cell index is monotonic in the coordinate), so the result is that of testing every
  // track.
  const Eigen::Vector2d extent = all_.sizes();
  const double cell_m = std::max(1.0, std::max(extent.x(), extent.y()) / kGridCells);
  inv_cell_ = 1.0 / cell_m;
  origin_ = all_.min() - Eigen::Vector2d::Constant(cell_m);
  nx_ = std::floor((extent.x() + cell_m) * inv_cell_) + 2.0;
  ny_ = std::floor((extent.y() + cell_m) * inv_cell_) + 2.0;
  grid_.assign(static_cast<size_t>(nx_) * static_cast<size_t>(ny_), 0);
  for (size_t k = 0; k < tracks.size(); ++k) {
    const auto bit = static_cast<uint16_t>(1u << std::min<size_t>(k, 15));
    const Eigen::Vector2d lo = sweeps_[k].min(), hi = sweeps_[k].max();
    for (size_t iy = Cell(lo.y(), origin_.y(), ny_); iy <= Cell(hi.y(), origin_.y(), ny_); ++iy) {
      for (size_t ix = Cell(lo.x(), origin_.x(), nx_); ix <= Cell(hi.x(), origin_.x(), nx_); ++ix)
        grid_[iy * static_cast<size_t>(nx_) + ix] |= bit;
    }
  }
}

size_t TrackDeskew::Cell(double coordinate, double origin_m, double cells) const {
  // std::max first: a NaN coordinate goes to the empty cell 0.
  return static_cast<size_t>(
      std::min(cells - 1.0, std::max(0.0, (coordinate - origin_m) * inv_cell_)));
}

void TrackDeskew::Apply(std::span<core::CloudPoint> points) const {
  if (tracks_.empty()) return;
  const auto row = static_cast<size_t>(nx_);
  // A column's points share their age, and a car's points come together: the turn's cosine and
  // sine are kept for the last track and age (the same bits as computing them again).
  size_t turned_track = tracks_.size();
  double turned_age = 0.0, cos_turn = 1.0, sin_turn = 0.0;
  for (core::CloudPoint& p : points) {
    const uint16_t cell =
        grid_[Cell(p.y_m, origin_.y(), ny_) * row + Cell(p.x_m, origin_.x(), nx_)];
    if (cell == 0 || p.age_s <= 0.0f) continue;
    const Eigen::Vector2d xy(p.x_m, p.y_m);
    const double age = p.age_s;
    // The track whose box the point lies deepest in claims it: a point in a slow track's margin
    // may be a passing car's.
    double best_excess = config_.margin_m;
    bool claimed = false;
    Eigen::Vector2d best = xy;
    for (size_t k = 0; k < tracks_.size(); ++k) {
      if (!(cell & (1u << std::min<size_t>(k, 15))) || !sweeps_[k].contains(xy)) continue;
      const TrackMotion& t = tracks_[k];
      // The car's motion over the point's age, as a rigid move: its centre then was
      // centre - v age; it has since turned by yaw_rate age about it. The turn keeps the
      // distance to the centre, so the bounding circle is tested before any trigonometry.
      const Eigen::Vector2d then = xy - (t.box.centre - t.velocity_mps * age);
      if (then.squaredNorm() > reach_m_[k] * reach_m_[k]) continue;
      if (k != turned_track || age != turned_age) {
        const double turn = t.yaw_rate_radps * age;
        cos_turn = std::cos(turn);
        sin_turn = std::sin(turn);
        turned_track = k;
        turned_age = age;
      }
      const Eigen::Vector2d d(cos_turn * then.x() - sin_turn * then.y(),
                              sin_turn * then.x() + cos_turn * then.y());
      const double excess = std::max(std::abs(d.dot(t.box.axis())) - 0.5 * t.box.length_m,
                                     std::abs(d.dot(t.box.normal())) - 0.5 * t.box.width_m);
      if (excess > best_excess || (claimed && excess == best_excess)) continue;
      best_excess = excess;
      best = t.box.centre + d;
      claimed = true;
    }
    if (claimed) {
      p.x_m = static_cast<float>(best.x());
      p.y_m = static_cast<float>(best.y());
    }
  }
}

float OldestAge(const core::PointCloud& cloud) {
  float oldest_s = 0.0f;
  for (const core::CloudPoint& p : cloud) oldest_s = std::max(oldest_s, p.age_s);
  return oldest_s;
}

void DeskewTrackedObjects(const std::vector<TrackMotion>& tracks, const ObjectDeskewConfig& config,
                          core::PointCloud& cloud) {
  if (tracks.empty()) return;
  const TrackDeskew deskew(tracks, config, OldestAge(cloud));
  ForEachChunk(cloud.size(), kChunk, [&](size_t, size_t begin, size_t end) {
    deskew.Apply(std::span<core::CloudPoint>(cloud).subspan(begin, end - begin));
  });
}

}  // namespace jointsim::perception

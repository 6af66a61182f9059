#include "planning/collision_check.h"

#include <algorithm>
#include <cmath>

#include "core/pose2.h"

namespace jointsim::planning {

namespace {

struct Hit {
  size_t segment = 0;
  double t = 0.0;  ///< along the crossed path line's segment
  PathLine line = PathLine::kCentre;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
};

// The three checked lines' segments k, and the box around all of them.
struct Corridor {
  std::span<const Eigen::Vector2d> centre, left, right;
  std::vector<Aabb> segment_boxes;
  Aabb all;
};

Corridor MakeCorridor(std::span<const Eigen::Vector2d> centre, const CollisionResult& result) {
  Corridor corridor{centre, result.left_line_ego, result.right_line_ego, {}, {}};
  corridor.segment_boxes.resize(centre.size() - 1);
  for (size_t k = 0; k + 1 < centre.size(); ++k) {
    Aabb& box = corridor.segment_boxes[k];
    for (const size_t i : {k, k + 1}) {
      box.Extend(centre[i]);
      box.Extend(corridor.left[i]);
      box.Extend(corridor.right[i]);
    }
    corridor.all.Extend(box.min);
    corridor.all.Extend(box.max);
  }
  return corridor;
}

// Algorithm 2, lines 4-12, for one VBoundSet: the lowest path segment in [0, last] that any of
// the bounding lines crosses (the point PopRight stops before), the nearest crossing in it.
std::optional<Hit> FirstHit(const Corridor& corridor, const ExtendedBound& bound, size_t last) {
  const std::span<const Eigen::Vector2d> lines[3] = {corridor.centre, corridor.left,
                                                     corridor.right};
  for (size_t k = 0; k <= last; ++k) {
    if (!corridor.segment_boxes[k].Overlaps(bound.aabb)) continue;  // early reject
    std::optional<Hit> hit;
    for (int l = 0; l < 3; ++l) {
      const Segment path{lines[l][k], lines[l][k + 1]};
      for (const Segment& line : bound.lines) {
        const std::optional<double> t = IntersectSegments(path, line);
        if (t && (!hit || *t < hit->t)) {
          hit = Hit{k, *t, static_cast<PathLine>(l), path.a + *t * (path.b - path.a)};
        }
      }
    }
    if (hit) return hit;
  }
  return std::nullopt;
}

bool EntirelyBehind(const core::Obstacle& obstacle, double ego_length_m) {
  const auto corners = obstacle.box.Corners();
  return std::all_of(corners.begin(), corners.end(),
                     [&](const Eigen::Vector2d& c) { return c.x() < -0.5 * ego_length_m; });
}

Blocking Describe(const core::Obstacle& obstacle, int index, const Hit& hit, double s_m,
                  std::span<const Eigen::Vector2d> path, const PlannerConfig& config) {
  Blocking b;
  b.index = index;
  b.id = obstacle.id;
  b.segment = hit.segment;
  b.line = hit.line;
  b.point_ego = hit.point;
  b.distance_along_path_m = s_m;
  b.distance_euclidean_m = (hit.point - path[0]).norm();
  b.speed_mps = obstacle.speed_mps();
  b.yaw_rad = obstacle.box.yaw_rad;
  b.motion_heading_rad = std::atan2(obstacle.velocity_mps.y(), obstacle.velocity_mps.x());
  const Eigen::Vector2d tangent = path[hit.segment + 1] - path[hit.segment];
  b.path_heading_rad = std::atan2(tangent.y(), tangent.x());
  const bool moving = b.speed_mps > config.lead_min_speed_mps;
  const double heading = moving ? b.motion_heading_rad : b.yaw_rad;
  b.heading_difference_rad = core::WrapAngle(heading - b.path_heading_rad);
  b.is_lead =
      moving && std::abs(b.heading_difference_rad) < config.same_direction_deg * core::kPi / 180.0;
  return b;
}

}  // namespace

CollisionResult CheckCollisions(std::span<const Eigen::Vector2d> path_ego,
                                std::span<const double> path_s_m,
                                std::span<const core::Obstacle> obstacles_ego,
                                const PlannerConfig& config) {
  CollisionResult result;
  const double half_width_m = 0.5 * config.ego_width_m + config.lateral_margin_m;
  result.left_line_ego = OffsetPolyline(path_ego, half_width_m);
  result.right_line_ego = OffsetPolyline(path_ego, -half_width_m);
  // Algorithm 1, lines 3-6: the BoundingList (InfoList is the obstacle list itself).
  result.bounds.reserve(obstacles_ego.size());
  result.bound_obstacle.reserve(obstacles_ego.size());
  for (size_t i = 0; i < obstacles_ego.size(); ++i) {
    const core::Obstacle& obstacle = obstacles_ego[i];
    if (!obstacle.confirmed && !config.use_unconfirmed_obstacles) continue;
    if (EntirelyBehind(obstacle, config.ego_length_m)) continue;
    result.bounds.push_back(MakeExtendedBound(obstacle, config.t_est_s));
    result.bound_obstacle.push_back(static_cast<int>(i));
  }
  if (path_ego.size() < 2) {
    result.collision_free_path_ego.assign(path_ego.begin(), path_ego.end());
    return result;
  }
  // Algorithm 1, line 7: IntersectCheck.
  const Corridor corridor = MakeCorridor(path_ego, result);
  const auto arc_length = [&](const Hit& h) {
    return path_s_m[h.segment] + h.t * (path_s_m[h.segment + 1] - path_s_m[h.segment]);
  };
  std::optional<Hit> best;
  size_t best_bound = 0;
  for (size_t b = 0; b < result.bounds.size(); ++b) {
    if (!corridor.all.Overlaps(result.bounds[b].aabb)) continue;
    const size_t last = best ? best->segment : path_ego.size() - 2;
    const std::optional<Hit> hit = FirstHit(corridor, result.bounds[b], last);
    if (hit && (!best || hit->segment < best->segment || arc_length(*hit) < arc_length(*best))) {
      best = hit;
      best_bound = b;
    }
  }
  const size_t kept = best ? best->segment + 1 : path_ego.size();
  result.collision_free_path_ego.assign(path_ego.begin(),
                                        path_ego.begin() + static_cast<std::ptrdiff_t>(kept));
  if (best) {
    const int index = result.bound_obstacle[best_bound];
    // Algorithm 1, lines 8-9: the blocking vehicle's measurements from the InfoList.
    result.blocking = Describe(obstacles_ego[static_cast<size_t>(index)], index, *best,
                               arc_length(*best), path_ego, config);
  }
  return result;
}

}  // namespace jointsim::planning

#include "sim/traffic/lane_change.h"

#include <algorithm>
#include <cmath>

namespace jointsim::sim {

int NeighbourLane(const Town& town, int lane_id, int side) {
  const Lane& lane = town.lane(lane_id);
  if (lane.kind != LaneKind::kRoad) return -1;
  const Eigen::Vector2d start = lane.centre.points().front();
  const double heading = lane.centre.HeadingAt(0.0);
  for (const Lane& other : town.lanes) {
    if (other.kind != LaneKind::kRoad || other.road_id != lane.road_id || other.id == lane.id)
      continue;
    if (std::abs(core::WrapAngle(other.centre.HeadingAt(0.0) - heading)) > kSameDirectionMaxRad)
      continue;
    const auto p = lane.centre.Project(other.centre.points().front());
    if (std::abs(p.lateral_m - side * lane.width_m) < kNeighbourOffsetTolM &&
        (other.centre.points().front() - start).norm() <
            kNeighbourMaxStartLaneWidths * lane.width_m) {
      return other.id;
    }
  }
  return -1;
}

double LaneChangeWeight(double progress) { return progress * progress * (3.0 - 2.0 * progress); }

double LaneChangeWeightRate(double progress, double duration_s) {
  return 6.0 * progress * (1.0 - progress) / duration_s;
}

LaneChangePose BlendTowardLane(const core::Pose2& T_world_on_lane, const core::Polyline& target,
                               double progress, double duration_s, double speed_mps) {
  const Eigen::Vector2d here = T_world_on_lane.translation();
  const auto on_target = target.Project(here);
  const double w = LaneChangeWeight(progress);
  const Eigen::Vector2d there = target.PointAt(on_target.s_m);
  const Eigen::Vector2d p = (1.0 - w) * here + w * there;
  const double dw = LaneChangeWeightRate(progress, duration_s);
  const double lateral_speed = -on_target.lateral_m * dw;  // toward the target lane
  const double heading =
      T_world_on_lane.yaw_rad +
      std::atan2(lateral_speed, std::max(speed_mps, kMinLaneChangeHeadingSpeedMps));
  return {{p.x(), p.y(), core::WrapAngle(heading)}, on_target.s_m};
}

}  // namespace jointsim::sim

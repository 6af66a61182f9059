#pragma once
// Lane changes of scripted actors: which lane lies beside a lane, and the vehicle's pose as it
// blends from its lane onto the neighbour over a fixed duration. Free functions; Traffic keeps
// the progress of a change in flight.

#include "core/polyline.h"
#include "core/pose2.h"
#include "sim/town/town.h"

namespace jointsim::sim {

/// Road lanes of one road run the same direction when their start headings differ by less
/// than this, rad (about 11°; the opposite direction differs by about pi).
constexpr double kSameDirectionMaxRad = 0.2;
/// A neighbour's start lies one lane width to the side of ours within this, m.
constexpr double kNeighbourOffsetTolM = 0.5;
/// ... and no more than this many lane widths from our start (not a lane further down the road).
constexpr double kNeighbourMaxStartLaneWidths = 2.0;

/// The road lane beside lane_id in the same direction (side +1 left, -1 right), or -1.
int NeighbourLane(const Town& town, int lane_id, int side);

/// The lateral blend weight w(p) = 3 p^2 - 2 p^3 (smoothstep) at progress p in [0, 1]: 0 and 1
/// at the ends with zero slope, so the lateral speed is zero when a change starts and ends.
double LaneChangeWeight(double progress);
/// dw/dt for a change that lasts duration_s: 6 p (1 - p) / duration_s, 1/s.
double LaneChangeWeightRate(double progress, double duration_s);

/// Floor of the forward speed under the heading's atan2, m/s: a car changing lanes at a crawl
/// turns toward the target lane at most atan(lateral speed / 0.5 m/s), not 90°.
constexpr double kMinLaneChangeHeadingSpeedMps = 0.5;

struct LaneChangePose {
  core::Pose2 T_world_vehicle;  ///< blended pose
  double target_s_m = 0.0;      ///< arc length of the vehicle's projection on the target lane
};

/// The pose at progress (after this step) of a change onto target: the on-lane pose
/// T_world_on_lane moved by w(progress) toward its projection on target, turned by the lateral
/// speed's angle to the forward speed speed_mps.
LaneChangePose BlendTowardLane(const core::Pose2& T_world_on_lane, const core::Polyline& target,
                               double progress, double duration_s, double speed_mps);

}  // namespace jointsim::sim

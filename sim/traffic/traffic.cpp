#include "sim/traffic/traffic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/traffic/idm.h"

namespace jointsim::sim {
namespace {

constexpr double kPlanAheadM = 150.0;      // planned lanes beyond the vehicle
constexpr double kLookAheadM = 100.0;      // leaders searched this far along the path
constexpr double kMaxLateralAccel = 2.5;   // m/s^2, sets the speed cap in curves
constexpr double kStopLineMarginM = 0.5;   // stop this far before the line
constexpr double kFollowingRangeM = 40.0;  // a binding leader closer than this is "following"
constexpr double kConflictMarginM = 0.4;   // added to the largest vehicle's length and width

// Largest turning angle per unit length at any vertex: a discrete curvature.
double MaxCurvature(const core::Polyline& line) {
  const auto& p = line.points();
  double kappa = 0.0;
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const Eigen::Vector2d a = p[i] - p[i - 1];
    const Eigen::Vector2d b = p[i + 1] - p[i];
    const double turn = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    kappa = std::max(kappa, turn / (0.5 * (a.norm() + b.norm())));
  }
  return kappa;
}

// Centre poses of a vehicle of length L driving through a connector, from when its front
// reaches the stop line to when its rear leaves the junction, every 0.5 m.
std::vector<core::OrientedBox> SweptBoxes(const Town& town, const Lane& connector, double length_m,
                                          double width_m) {
  std::vector<core::OrientedBox> boxes;
  const Lane& before = town.lanes[static_cast<size_t>(connector.predecessors.front())];
  const Lane& after = town.lanes[static_cast<size_t>(connector.successors.front())];
  const auto add = [&](const core::Polyline& line, double s) {
    boxes.push_back({line.PointAt(s), line.HeadingAt(s), length_m, width_m});
  };
  const double half = 0.5 * length_m;
  for (double s = std::max(0.0, before.centre.length() - half); s < before.centre.length();
       s += 0.5)
    add(before.centre, s);
  for (double s = 0.0; s < connector.centre.length(); s += 0.5) add(connector.centre, s);
  for (double s = 0.0; s <= std::min(half, after.centre.length()); s += 0.5) add(after.centre, s);
  return boxes;
}

bool AnyOverlap(const std::vector<core::OrientedBox>& a, const std::vector<core::OrientedBox>& b) {
  for (const auto& x : a) {
    for (const auto& y : b) {
      const double reach = 0.5 * (x.length_m + y.length_m) + 0.5 * (x.width_m + y.width_m);
      if ((x.centre - y.centre).squaredNorm() > reach * reach) continue;
      if (core::BoxesOverlap(x, y)) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::vector<int>> ConnectorConflicts(const Town& town, double length_m,
                                                 double width_m) {
  std::vector<std::vector<int>> conflicts(town.lanes.size());
  for (const Lane& lane : town.lanes) conflicts[static_cast<size_t>(lane.id)] = lane.conflicts;
  for (const Junction& junction : town.junctions) {
    std::vector<std::vector<core::OrientedBox>> swept;
    for (int c : junction.connectors) {
      swept.push_back(SweptBoxes(town, town.lanes[static_cast<size_t>(c)], length_m, width_m));
    }
    for (size_t i = 0; i < junction.connectors.size(); ++i) {
      for (size_t j = i + 1; j < junction.connectors.size(); ++j) {
        const Lane& a = town.lanes[static_cast<size_t>(junction.connectors[i])];
        const Lane& b = town.lanes[static_cast<size_t>(junction.connectors[j])];
        if (a.predecessors == b.predecessors) continue;  // one after the other, never side by side
        if (!AnyOverlap(swept[i], swept[j])) continue;
        conflicts[static_cast<size_t>(a.id)].push_back(b.id);
        conflicts[static_cast<size_t>(b.id)].push_back(a.id);
      }
    }
  }
  for (auto& list : conflicts) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return conflicts;
}

const char* DriveCaseName(DriveCase c) {
  switch (c) {
    case DriveCase::kFree:
      return "free";
    case DriveCase::kFollowing:
      return "following";
    case DriveCase::kStopLine:
      return "stop";
  }
  return "?";
}

Traffic::Traffic(const Town& town, const IdmConfig& idm, uint64_t seed)
    : town_(town), idm_(idm), route_rng_(seed, core::RandomPurpose::kRouteChoice) {
  for (const Lane& lane : town.lanes) {
    const double kappa = MaxCurvature(lane.centre);
    const double curve_cap = kappa > 1e-6 ? std::sqrt(kMaxLateralAccel / kappa) : INFINITY;
    lane_speed_cap_.push_back(std::min(lane.speed_limit_mps, curve_cap));
  }
  // Connectors conflict when the largest vehicle's footprint on one can touch it on the other
  // (the town's centre-line conflicts miss a truck's overhang on a tight turn).
  double length = 0.0, width = 0.0;
  for (const VehicleModel& m : VehicleModels()) {
    length = std::max(length, m.length_m);
    width = std::max(width, m.width_m);
  }
  conflicts_ = ConnectorConflicts(town, length + kConflictMarginM, width + kConflictMarginM);
  occupancy_.resize(town.lanes.size());
  connector_holders_.assign(town.lanes.size(), 0);
  blocked_.assign(town.lanes.size(), 0);
}

void Traffic::AddDriver(const DriverSpec& spec) {
  if (spec.model == nullptr || spec.lane_id < 0 ||
      spec.lane_id >= static_cast<int>(town_.lanes.size())) {
    throw std::invalid_argument("Traffic::AddDriver: bad model or lane");
  }
  Driver d;
  d.model = spec.model;
  d.speed_factor = spec.speed_factor;
  d.path = {spec.lane_id};
  d.external = spec.external;
  d.ignore_junctions = spec.ignore_junctions;
  drivers_.push_back(d);
  DriverStatus st;
  st.actor_id = spec.actor_id;
  st.lane_id = spec.lane_id;
  st.s_m = spec.s_m;
  st.speed_mps = spec.speed_mps;
  const Lane& lane = town_.lanes[static_cast<size_t>(spec.lane_id)];
  const Eigen::Vector2d p = lane.centre.PointAt(spec.s_m);
  st.T_world_vehicle = {p.x(), p.y(), lane.centre.HeadingAt(spec.s_m)};
  status_.push_back(st);
  ExtendPath(drivers_.size() - 1);
}

void Traffic::ExtendPath(size_t i) {
  Driver& d = drivers_[i];
  if (d.external) return;  // its route is given
  double remaining = town_.lanes[static_cast<size_t>(d.path[0])].centre.length() - status_[i].s_m;
  for (size_t k = 1; k < d.path.size(); ++k) {
    remaining += town_.lanes[static_cast<size_t>(d.path[k])].centre.length();
  }
  while (remaining < kPlanAheadM) {
    const Lane& last = town_.lanes[static_cast<size_t>(d.path.back())];
    if (last.successors.empty()) break;  // the town tests forbid dead ends
    const uint64_t counter = (static_cast<uint64_t>(status_[i].actor_id) << 32) | d.choices++;
    const auto n = static_cast<uint32_t>(last.successors.size());
    int next = last.successors[route_rng_.Below(counter, n)];
    if (d.scripted) {
      // Scripted actors go straight through junctions where they can: a scenario places them
      // to meet the ego, so their way must not depend on the seed.
      for (int succ : last.successors) {
        if (town_.lanes[static_cast<size_t>(succ)].turn == TurnKind::kStraight) next = succ;
      }
    }
    d.path.push_back(next);
    remaining += town_.lanes[static_cast<size_t>(next)].centre.length();
  }
}

void Traffic::BuildOccupancy() {
  for (auto& lane : occupancy_) lane.clear();
  for (size_t i = 0; i < drivers_.size(); ++i) {
    const Driver& d = drivers_[i];
    const DriverStatus& st = status_[i];
    occupancy_[static_cast<size_t>(d.path[0])].push_back({st.s_m, static_cast<int>(i)});
    // A vehicle whose rear still hangs over the previous lane occupies it too.
    const double rear = st.s_m - d.model->length_m / 2;
    if (rear < 0.0 && d.previous_lane >= 0) {
      const double prev_len = town_.lanes[static_cast<size_t>(d.previous_lane)].centre.length();
      occupancy_[static_cast<size_t>(d.previous_lane)].push_back(
          {prev_len + st.s_m, static_cast<int>(i)});
    }
  }
  for (auto& lane : occupancy_) std::sort(lane.begin(), lane.end());
}

void Traffic::ReleaseGrants(double t_s) {
  std::fill(connector_holders_.begin(), connector_holders_.end(), 0);
  for (size_t i = 0; i < drivers_.size(); ++i) {
    Driver& d = drivers_[i];
    if (d.granted_connector < 0) continue;
    const bool on_it = d.path[0] == d.granted_connector;
    const bool rear_on_it =
        d.previous_lane == d.granted_connector && status_[i].s_m - d.model->length_m / 2 < 0.0;
    const bool before_it = d.path.size() > 1 && d.path[1] == d.granted_connector;
    // A grant not yet used lapses when the light turns against the driver while it can still
    // stop (yellow far enough away, or red): a grant is a permission, not a commitment.
    if (before_it && !SignalAllows(i, t_s)) {
      d.granted_connector = -1;
      continue;
    }
    if (on_it || rear_on_it || before_it) {
      ++connector_holders_[static_cast<size_t>(d.granted_connector)];
    } else {
      d.granted_connector = -1;
    }
  }
}

double Traffic::DistanceToStopLine(size_t i) const {
  const Driver& d = drivers_[i];
  return town_.lanes[static_cast<size_t>(d.path[0])].centre.length() - status_[i].s_m -
         d.model->length_m / 2;
}

bool Traffic::ExitHasRoom(size_t i, int connector) const {
  const int exit_lane = town_.lanes[static_cast<size_t>(connector)].successors.front();
  double free_m = INFINITY;
  const auto& on_exit = occupancy_[static_cast<size_t>(exit_lane)];
  if (!on_exit.empty()) {
    const size_t j = static_cast<size_t>(on_exit.front().driver);
    free_m = on_exit.front().s_m - drivers_[j].model->length_m / 2;
  }
  // Space already promised to drivers holding connectors into the same exit.
  for (size_t j = 0; j < drivers_.size(); ++j) {
    const int g = drivers_[j].granted_connector;
    if (g < 0 || drivers_[j].path[0] == exit_lane) continue;
    if (town_.lanes[static_cast<size_t>(g)].successors.front() == exit_lane) {
      free_m -= drivers_[j].model->length_m + idm_.min_gap_m;
    }
  }
  return free_m >= drivers_[i].model->length_m + idm_.min_gap_m + 1.0;
}

void Traffic::GrantJunctions(double t_s) {
  // Requesters: the first driver on each lane that ends at a junction, once it is within its
  // braking distance (plus a margin) of the stop line. Served first come, first served; a
  // driver that must wait blocks later drivers whose connectors conflict with its own, so no
  // driver waits forever (no starvation) and none enters while a conflicting connector is held.
  requesters_.clear();
  for (size_t i = 0; i < drivers_.size(); ++i) {
    Driver& d = drivers_[i];
    const Lane& lane = town_.lanes[static_cast<size_t>(d.path[0])];
    if (lane.kind != LaneKind::kRoad || lane.junction_id < 0 || d.path.size() < 2) continue;
    if (d.granted_connector >= 0 || d.ignore_junctions) continue;
    const auto& occ = occupancy_[static_cast<size_t>(d.path[0])];
    // First in lane: no driver of this lane ahead of it.
    bool first = true;
    for (auto it = occ.rbegin(); it != occ.rend(); ++it) {
      if (drivers_[static_cast<size_t>(it->driver)].path[0] != d.path[0]) continue;
      first = it->driver == static_cast<int>(i);
      break;
    }
    // Request as soon as the stop line enters the IDM's interaction range (its desired gap to a
    // standing obstacle), so a driver with a free junction never brakes for the line at all.
    const double v = status_[i].speed_mps;
    const double interaction_m =
        idm_.min_gap_m + v * idm_.time_headway_s +
        v * v / (2.0 * std::sqrt(idm_.max_accel_mps2 * idm_.comfort_decel_mps2));
    const double approach_m = std::max(15.0, interaction_m + 10.0);
    if (!first || DistanceToStopLine(i) > approach_m) continue;
    if (d.request_tick < 0) d.request_tick = tick_;
    requesters_.push_back(i);
  }
  std::sort(requesters_.begin(), requesters_.end(), [&](size_t a, size_t b) {
    return drivers_[a].request_tick < drivers_[b].request_tick ||
           (drivers_[a].request_tick == drivers_[b].request_tick && a < b);
  });
  for (size_t i : requesters_) {
    Driver& d = drivers_[i];
    const int connector = d.path[1];
    if (!SignalAllows(i, t_s)) continue;
    bool conflict = false;
    for (int other : conflicts_[static_cast<size_t>(connector)]) {
      const auto o = static_cast<size_t>(other);
      conflict = conflict || connector_holders_[o] > 0 || blocked_[o] != 0;
    }
    if (!conflict && ExitHasRoom(i, connector)) {
      d.granted_connector = connector;
      d.request_tick = -1;
      ++connector_holders_[static_cast<size_t>(connector)];
    } else {
      blocked_[static_cast<size_t>(connector)] = 1;
    }
  }
  for (size_t i : requesters_) blocked_[static_cast<size_t>(drivers_[i].path[1])] = 0;
}

bool Traffic::SignalAllows(size_t i, double t_s) const {
  const Lane& lane = town_.lanes[static_cast<size_t>(drivers_[i].path[0])];
  const Junction& junction = town_.junctions[static_cast<size_t>(lane.junction_id)];
  if (junction.traffic_light < 0) return true;
  const TrafficLight& light = town_.traffic_lights[static_cast<size_t>(junction.traffic_light)];
  switch (light.StateFor(lane.id, t_s)) {
    case SignalState::kGreen:
      return true;
    case SignalState::kRed:
      return false;
    case SignalState::kYellow: {
      // Go on yellow only when stopping would take more than the comfortable deceleration.
      const double v = status_[i].speed_mps;
      const double dist = std::max(DistanceToStopLine(i), 0.01);
      return v * v / (2.0 * dist) > idm_.comfort_decel_mps2;
    }
  }
  return false;
}

bool Traffic::MustStopAtLine(size_t i) const {
  const Driver& d = drivers_[i];
  if (d.ignore_junctions) return false;
  const Lane& lane = town_.lanes[static_cast<size_t>(d.path[0])];
  return lane.kind == LaneKind::kRoad && lane.junction_id >= 0 && d.path.size() > 1 &&
         d.granted_connector != d.path[1];
}

Traffic::Leader Traffic::FindLeader(size_t i) const {
  const Driver& d = drivers_[i];
  const DriverStatus& st = status_[i];
  const double half_len = d.model->length_m / 2;
  // Distance from our centre to the start of path[k].
  double offset = -st.s_m;
  for (size_t k = 0; k < d.path.size() && offset < kLookAheadM; ++k) {
    const int lane = d.path[k];
    for (const Occupant& o : occupancy_[static_cast<size_t>(lane)]) {
      if (o.driver == static_cast<int>(i)) continue;
      if (k == 0 && o.s_m <= st.s_m) continue;
      const auto j = static_cast<size_t>(o.driver);
      const double gap = offset + o.s_m - half_len - drivers_[j].model->length_m / 2;
      return {o.driver, gap};
    }
    offset += town_.lanes[static_cast<size_t>(lane)].centre.length();
  }
  return {-1, kNoLeader};
}

void Traffic::ComputeAcceleration(size_t i, double t_s) {
  const Driver& d = drivers_[i];
  DriverStatus& st = status_[i];
  const double v = st.speed_mps;
  const double half_len = d.model->length_m / 2;
  st.desired_speed_mps = d.speed_factor * lane_speed_cap_[static_cast<size_t>(d.path[0])];

  const double a_free = IdmAcceleration(idm_, v, st.desired_speed_mps, kNoLeader, 0.0);
  double a = a_free;
  st.drive_case = DriveCase::kFree;

  const Leader leader = FindLeader(i);
  st.leader_actor = leader.driver >= 0 ? status_[static_cast<size_t>(leader.driver)].actor_id : -1;
  st.leader_gap_m = leader.gap_m;
  st.leader_speed_mps =
      leader.driver >= 0 ? status_[static_cast<size_t>(leader.driver)].speed_mps : 0.0;
  if (leader.driver >= 0) {
    const double a_follow =
        IdmAcceleration(idm_, v, st.desired_speed_mps, leader.gap_m, st.leader_speed_mps);
    if (a_follow < a) {
      a = a_follow;
      if (leader.gap_m < std::max(kFollowingRangeM, 3.0 * v)) st.drive_case = DriveCase::kFollowing;
    }
  }

  if (d.scripted) {
    // The script replaces the free-road term; following and stop lines still bind.
    const double dv = d.script.target_speed_mps - v;
    const double a_script = dv >= 0.0 ? std::min(d.script.accel_mps2, dv / dt_s_)
                                      : std::max(-d.script.decel_mps2, dv / dt_s_);
    a = leader.driver >= 0
            ? std::min(a_script, IdmAcceleration(idm_, v, std::max(d.script.target_speed_mps, 0.1),
                                                 leader.gap_m, st.leader_speed_mps))
            : a_script;
    st.desired_speed_mps = d.script.target_speed_mps;
    st.accel_mps2 = std::clamp(a, -std::max(d.model->max_decel_mps2, d.script.decel_mps2),
                               d.model->max_accel_mps2);
    st.held_by_red = false;
    return;
  }

  // Slow down ahead of lanes with a lower cap (curves, lower limits): constant deceleration
  // that reaches the cap at the lane's start with the front bumper.
  double offset = town_.lanes[static_cast<size_t>(d.path[0])].centre.length() - st.s_m - half_len;
  for (size_t k = 1; k < d.path.size() && offset < kLookAheadM; ++k) {
    const double cap = d.speed_factor * lane_speed_cap_[static_cast<size_t>(d.path[k])];
    if (v > cap) a = std::min(a, (cap * cap - v * v) / (2.0 * std::max(offset, 1.0)));
    offset += town_.lanes[static_cast<size_t>(d.path[k])].centre.length();
  }

  // A stop line we may not pass: a standing virtual leader at the line.
  st.held_by_red = false;
  if (MustStopAtLine(i)) {
    const double gap = DistanceToStopLine(i) - kStopLineMarginM;
    const double a_stop = IdmAcceleration(idm_, v, st.desired_speed_mps, gap, 0.0);
    if (a_stop < a) {
      a = a_stop;
      st.drive_case = DriveCase::kStopLine;
    }
    st.held_by_red = !SignalAllows(i, t_s);
  }
  st.accel_mps2 = std::clamp(a, -d.model->max_decel_mps2, d.model->max_accel_mps2);
}

void Traffic::Integrate(size_t i, double dt_s) {
  Driver& d = drivers_[i];
  DriverStatus& st = status_[i];
  const double v0 = st.speed_mps;
  const double v1 = v0 + st.accel_mps2 * dt_s;
  double ds = 0.0;
  if (v1 < 0.0) {
    ds = v0 * v0 / (2.0 * -st.accel_mps2);  // stops within the step
    st.speed_mps = 0.0;
  } else {
    ds = 0.5 * (v0 + v1) * dt_s;
    st.speed_mps = v1;
  }
  st.s_m += ds;
  if (MustStopAtLine(i)) {
    // Never roll past a stop line we have no grant for (IDM brakes in time except when a light
    // changes under a driver that was already too close to stop comfortably).
    const double limit =
        town_.lanes[static_cast<size_t>(d.path[0])].centre.length() - d.model->length_m / 2;
    if (st.s_m > limit) {
      st.s_m = limit;
      st.speed_mps = 0.0;
    }
  }
  while (st.s_m > town_.lanes[static_cast<size_t>(d.path[0])].centre.length()) {
    st.s_m -= town_.lanes[static_cast<size_t>(d.path[0])].centre.length();
    d.previous_lane = d.path[0];
    d.path.erase(d.path.begin());
  }
  ExtendPath(i);
  st.lane_id = d.path[0];
  const Lane& lane = town_.lanes[static_cast<size_t>(d.path[0])];
  const Eigen::Vector2d p = lane.centre.PointAt(st.s_m);
  st.T_world_vehicle = {p.x(), p.y(), lane.centre.HeadingAt(st.s_m)};
  if (d.change_to >= 0) AdvanceLaneChange(i, dt_s);
}

void Traffic::AdvanceLaneChange(size_t i, double dt_s) {
  Driver& d = drivers_[i];
  DriverStatus& st = status_[i];
  d.change_progress = std::min(1.0, d.change_progress + dt_s / d.change_duration_s);
  const core::Polyline& target = town_.lanes[static_cast<size_t>(d.change_to)].centre;
  const Eigen::Vector2d here = st.T_world_vehicle.translation();
  const auto on_target = target.Project(here);
  // Smoothstep blend from the current lane to the target: zero lateral speed at both ends.
  const double w = d.change_progress * d.change_progress * (3.0 - 2.0 * d.change_progress);
  const Eigen::Vector2d there = target.PointAt(on_target.s_m);
  const Eigen::Vector2d p = (1.0 - w) * here + w * there;
  const double dw = 6.0 * d.change_progress * (1.0 - d.change_progress) / d.change_duration_s;
  const double lateral_speed = -on_target.lateral_m * dw;  // toward the target lane
  const double heading =
      st.T_world_vehicle.yaw_rad + std::atan2(lateral_speed, std::max(st.speed_mps, 0.5));
  st.T_world_vehicle = {p.x(), p.y(), core::WrapAngle(heading)};
  if (d.change_progress >= 1.0) {
    d.previous_lane = d.path[0];
    d.path.assign(1, d.change_to);
    st.s_m = on_target.s_m;
    st.lane_id = d.change_to;
    d.change_to = -1;
    ExtendPath(i);
  }
}

void Traffic::SetSpeedScript(int driver, const SpeedScript& script) {
  Driver& d = drivers_[static_cast<size_t>(driver)];
  const bool replan = !d.scripted;
  d.scripted = true;
  d.script = script;
  if (replan) {
    d.path.resize(1);  // plan again with the straight-through preference
    ExtendPath(static_cast<size_t>(driver));
  }
}

int Traffic::NeighbourLane(int lane_id, int side) const {
  const Lane& lane = town_.lanes[static_cast<size_t>(lane_id)];
  if (lane.kind != LaneKind::kRoad) return -1;
  const Eigen::Vector2d start = lane.centre.points().front();
  const double heading = lane.centre.HeadingAt(0.0);
  for (const Lane& other : town_.lanes) {
    if (other.kind != LaneKind::kRoad || other.road_id != lane.road_id || other.id == lane.id)
      continue;
    if (std::abs(core::WrapAngle(other.centre.HeadingAt(0.0) - heading)) > 0.2) continue;
    const auto p = lane.centre.Project(other.centre.points().front());
    if (std::abs(p.lateral_m - side * lane.width_m) < 0.5 &&
        (other.centre.points().front() - start).norm() < 2.0 * lane.width_m) {
      return other.id;
    }
  }
  return -1;
}

bool Traffic::StartLaneChange(int driver, int side, double duration_s) {
  Driver& d = drivers_[static_cast<size_t>(driver)];
  const int to = NeighbourLane(d.path[0], side);
  if (to < 0) return false;
  d.change_to = to;
  d.change_progress = 0.0;
  d.change_duration_s = duration_s;
  return true;
}

void Traffic::SetExternalState(int driver, const std::vector<int>& lanes_ahead, double s_m,
                               double speed_mps, const core::Pose2& T_world_vehicle) {
  const auto i = static_cast<size_t>(driver);
  Driver& d = drivers_[i];
  if (!d.external || lanes_ahead.empty()) {
    throw std::logic_error("Traffic::SetExternalState: not an external driver, or no lanes");
  }
  if (lanes_ahead.front() != d.path.front()) d.previous_lane = d.path.front();
  d.path.assign(lanes_ahead.begin(), lanes_ahead.end());
  DriverStatus& st = status_[i];
  st.lane_id = d.path.front();
  st.s_m = s_m;
  st.speed_mps = speed_mps;
  st.T_world_vehicle = T_world_vehicle;
}

double Traffic::StopLineDistance(int driver) const {
  const auto i = static_cast<size_t>(driver);
  return MustStopAtLine(i) ? DistanceToStopLine(i) : -1.0;
}

void Traffic::Step(double t_s, double dt_s) {
  dt_s_ = dt_s;
  BuildOccupancy();
  ReleaseGrants(t_s);
  GrantJunctions(t_s);
  for (size_t i = 0; i < drivers_.size(); ++i) {
    if (!drivers_[i].external) {
      ComputeAcceleration(i, t_s);
    } else {
      status_[i].held_by_red = MustStopAtLine(i) && !SignalAllows(i, t_s);
    }
  }
  for (size_t i = 0; i < drivers_.size(); ++i) {
    if (!drivers_[i].external) Integrate(i, dt_s);
  }
  ++tick_;
}

}  // namespace jointsim::sim

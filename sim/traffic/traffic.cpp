#include "sim/traffic/traffic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "sim/common/enum_names.h"
#include "sim/traffic/lane_change.h"

namespace jointsim::sim {
namespace {

constexpr double kPlanAheadM = 150.0;  // planned lanes beyond the vehicle
constexpr double kLookAheadM = 100.0;  // leaders and lower caps searched this far along the path
// Lateral acceleration a driver accepts in a curve, m/s^2: sets the speed cap sqrt(a / kappa).
constexpr double kMaxLateralAccelMps2 = 2.5;
// Below this a lane counts as straight (a radius over 1000 km), 1/m: no curve cap.
constexpr double kStraightCurvaturePerM = 1e-6;
constexpr double kStopLineMarginM = 0.5;  // stop this far before the line
// A binding leader closer than kFollowingRangeM, or than kFollowingHeadwayS at our speed, is
// reported as "following"; further away it is only braking early.
constexpr double kFollowingRangeM = 40.0;
constexpr double kFollowingHeadwayS = 3.0;
constexpr double kConflictMarginM = 0.4;  // added to the largest vehicle's length and width
// The route generator's counter: the actor id above the low 32 bits, its choices counted below.
constexpr int kChoiceCounterBits = 32;

// Largest turning angle per unit length at any vertex: a discrete curvature, 1/m.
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

}  // namespace

const char* DriveCaseName(DriveCase c) {
  static constexpr std::array<EnumName<DriveCase>, 3> kNames = {
      {{DriveCase::kFree, "free"},
       {DriveCase::kFollowing, "following"},
       {DriveCase::kStopLine, "stop"}}};
  return EnumNameOf(kNames, c).data();  // the names are literals: NUL-terminated
}

Traffic::Traffic(const Town& town, const IdmConfig& idm, uint64_t seed)
    : town_(town), idm_(idm), route_rng_(seed, core::RandomPurpose::kRouteChoice) {
  for (const Lane& lane : town.lanes) {
    const double kappa = MaxCurvature(lane.centre);
    const double curve_cap =
        kappa > kStraightCurvaturePerM ? std::sqrt(kMaxLateralAccelMps2 / kappa) : INFINITY;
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
  const Lane& lane = town_.lane(spec.lane_id);
  const Eigen::Vector2d p = lane.centre.PointAt(spec.s_m);
  st.T_world_vehicle = {p.x(), p.y(), lane.centre.HeadingAt(spec.s_m)};
  status_.push_back(st);
  ExtendPath(drivers_.size() - 1);
}

void Traffic::ExtendPath(size_t i) {
  Driver& d = drivers_[i];
  if (d.external) return;  // its route is given
  double remaining = town_.lane(d.path[0]).centre.length() - status_[i].s_m;
  for (size_t k = 1; k < d.path.size(); ++k) {
    remaining += town_.lane(d.path[k]).centre.length();
  }
  while (remaining < kPlanAheadM) {
    const Lane& last = town_.lane(d.path.back());
    if (last.successors.empty()) break;  // the town tests forbid dead ends
    const uint64_t counter =
        (static_cast<uint64_t>(status_[i].actor_id) << kChoiceCounterBits) | d.choices++;
    const auto n = static_cast<uint32_t>(last.successors.size());
    int next = last.successors[route_rng_.Below(counter, n)];
    if (d.scripted) {
      // Scripted actors go straight through junctions where they can: a scenario places them
      // to meet the ego, so their way must not depend on the seed.
      for (int succ : last.successors) {
        if (town_.lane(succ).turn == TurnKind::kStraight) next = succ;
      }
    }
    d.path.push_back(next);
    remaining += town_.lane(next).centre.length();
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
      const double prev_len = town_.lane(d.previous_lane).centre.length();
      occupancy_[static_cast<size_t>(d.previous_lane)].push_back(
          {prev_len + st.s_m, static_cast<int>(i)});
    }
  }
  for (auto& lane : occupancy_) std::sort(lane.begin(), lane.end());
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
    offset += town_.lane(lane).centre.length();
  }
  return {-1, kNoLeader};
}

void Traffic::ComputeAcceleration(size_t i, double t_s) {
  const Driver& d = drivers_[i];
  DriverStatus& st = status_[i];
  const double v = st.speed_mps;
  st.desired_speed_mps = d.speed_factor * lane_speed_cap_[static_cast<size_t>(d.path[0])];

  double a = IdmAcceleration(idm_, v, st.desired_speed_mps, kNoLeader, 0.0);
  st.drive_case = DriveCase::kFree;

  const Leader leader = FindLeader(i);
  const DriverStatus* ahead =
      leader.driver >= 0 ? &status_[static_cast<size_t>(leader.driver)] : nullptr;
  st.leader_actor = ahead != nullptr ? ahead->actor_id : -1;
  st.leader_gap_m = leader.gap_m;
  st.leader_speed_mps = ahead != nullptr ? ahead->speed_mps : 0.0;
  if (ahead != nullptr) {
    const double a_follow =
        IdmAcceleration(idm_, v, st.desired_speed_mps, leader.gap_m, st.leader_speed_mps);
    if (a_follow < a) {
      a = a_follow;
      if (leader.gap_m < std::max(kFollowingRangeM, kFollowingHeadwayS * v))
        st.drive_case = DriveCase::kFollowing;
    }
  }

  if (d.scripted) {
    // The script replaces the free-road term; following still binds.
    st.desired_speed_mps = d.script.target_speed_mps;
    st.accel_mps2 =
        std::clamp(FollowScript(i, leader), -std::max(d.model->max_decel_mps2, d.script.decel_mps2),
                   d.model->max_accel_mps2);
    st.held_by_red = false;
    return;
  }
  a = SlowForCapsAhead(i, a);
  a = StopForLine(i, t_s, a);
  st.accel_mps2 = std::clamp(a, -d.model->max_decel_mps2, d.model->max_accel_mps2);
}

double Traffic::FollowScript(size_t i, const Leader& leader) const {
  const Driver& d = drivers_[i];
  const DriverStatus& st = status_[i];
  const double a_script = ScriptedAcceleration(d.script, st.speed_mps, dt_s_);
  if (leader.driver < 0) return a_script;
  // IdmAcceleration floors the desired speed at kIdmMinDesiredSpeedMps (a script to stop).
  return std::min(a_script, IdmAcceleration(idm_, st.speed_mps, d.script.target_speed_mps,
                                            leader.gap_m, st.leader_speed_mps));
}

double Traffic::SlowForCapsAhead(size_t i, double a) const {
  // Slow down ahead of lanes with a lower cap (curves, lower limits): constant deceleration
  // that reaches the cap at the lane's start with the front bumper.
  const Driver& d = drivers_[i];
  const double v = status_[i].speed_mps;
  double offset = town_.lane(d.path[0]).centre.length() - status_[i].s_m - d.model->length_m / 2;
  for (size_t k = 1; k < d.path.size() && offset < kLookAheadM; ++k) {
    const double cap = d.speed_factor * lane_speed_cap_[static_cast<size_t>(d.path[k])];
    if (v > cap) a = std::min(a, SlowDownAcceleration(v, cap, offset));
    offset += town_.lane(d.path[k]).centre.length();
  }
  return a;
}

double Traffic::StopForLine(size_t i, double t_s, double a) {
  // A stop line we may not pass: a standing virtual leader at the line.
  DriverStatus& st = status_[i];
  st.held_by_red = false;
  if (!MustStopAtLine(i)) return a;
  const double gap = DistanceToStopLine(i) - kStopLineMarginM;
  const double a_stop = IdmAcceleration(idm_, st.speed_mps, st.desired_speed_mps, gap, 0.0);
  if (a_stop < a) {
    a = a_stop;
    st.drive_case = DriveCase::kStopLine;
  }
  st.held_by_red = !SignalAllows(i, t_s);
  return a;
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
    const double limit = town_.lane(d.path[0]).centre.length() - d.model->length_m / 2;
    if (st.s_m > limit) {
      st.s_m = limit;
      st.speed_mps = 0.0;
    }
  }
  while (st.s_m > town_.lane(d.path[0]).centre.length()) {
    st.s_m -= town_.lane(d.path[0]).centre.length();
    d.previous_lane = d.path[0];
    d.path.erase(d.path.begin());
  }
  ExtendPath(i);
  st.lane_id = d.path[0];
  const Lane& lane = town_.lane(d.path[0]);
  const Eigen::Vector2d p = lane.centre.PointAt(st.s_m);
  st.T_world_vehicle = {p.x(), p.y(), lane.centre.HeadingAt(st.s_m)};
  if (d.change_to >= 0) AdvanceLaneChange(i, dt_s);
}

void Traffic::AdvanceLaneChange(size_t i, double dt_s) {
  Driver& d = drivers_[i];
  DriverStatus& st = status_[i];
  d.change_progress = std::min(1.0, d.change_progress + dt_s / d.change_duration_s);
  const LaneChangePose blended =
      BlendTowardLane(st.T_world_vehicle, town_.lane(d.change_to).centre, d.change_progress,
                      d.change_duration_s, st.speed_mps);
  st.T_world_vehicle = blended.T_world_vehicle;
  if (d.change_progress >= 1.0) {
    d.previous_lane = d.path[0];
    d.path.assign(1, d.change_to);
    st.s_m = blended.target_s_m;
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
  return sim::NeighbourLane(town_, lane_id, side);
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

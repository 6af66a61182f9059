// Traffic's side of junction reservation: who asks for a connector, who is granted one, when a
// grant lapses, and whether the stop line still binds. The rules that remember nothing are in
// junction_reservation.cpp.

#include <algorithm>
#include <cmath>

#include "sim/traffic/junction_reservation.h"
#include "sim/traffic/traffic.h"

namespace jointsim::sim {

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
  return town_.lane(d.path[0]).centre.length() - status_[i].s_m - d.model->length_m / 2;
}

bool Traffic::ExitHasRoom(size_t i, int connector) const {
  const int exit_lane = town_.lane(connector).successors.front();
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
    if (town_.lane(g).successors.front() == exit_lane) {
      free_m -= drivers_[j].model->length_m + idm_.min_gap_m;
    }
  }
  return ExitRoomSuffices(free_m, drivers_[i].model->length_m, idm_.min_gap_m);
}

bool Traffic::FirstInLane(size_t i) const {
  // No driver whose current lane is this one is ahead of it (a vehicle of the next lane whose
  // rear still hangs back over this lane does not count).
  const int lane = drivers_[i].path[0];
  const auto& occ = occupancy_[static_cast<size_t>(lane)];
  for (auto it = occ.rbegin(); it != occ.rend(); ++it) {
    if (drivers_[static_cast<size_t>(it->driver)].path[0] != lane) continue;
    return it->driver == static_cast<int>(i);
  }
  return true;
}

void Traffic::CollectJunctionRequests() {
  // Requesters: the first driver on each lane that ends at a junction, once its stop line is
  // within JunctionRequestRangeM (the IDM's range to a standing obstacle, plus a margin).
  requesters_.clear();
  for (size_t i = 0; i < drivers_.size(); ++i) {
    Driver& d = drivers_[i];
    const Lane& lane = town_.lane(d.path[0]);
    if (lane.kind != LaneKind::kRoad || lane.junction_id < 0 || d.path.size() < 2) continue;
    if (d.granted_connector >= 0 || d.ignore_junctions) continue;
    const bool first = FirstInLane(i);
    const double approach_m = JunctionRequestRangeM(idm_, status_[i].speed_mps);
    if (!first || DistanceToStopLine(i) > approach_m) continue;
    if (d.request_tick < 0) d.request_tick = tick_;
    requesters_.push_back(i);
  }
}

void Traffic::GrantJunctions(double t_s) {
  // Served first come, first served; a driver that must wait blocks later drivers whose
  // connectors conflict with its own, so no driver waits forever (no starvation) and none
  // enters while a conflicting connector is held.
  CollectJunctionRequests();
  std::sort(requesters_.begin(), requesters_.end(), [&](size_t a, size_t b) {
    return drivers_[a].request_tick < drivers_[b].request_tick ||
           (drivers_[a].request_tick == drivers_[b].request_tick && a < b);
  });
  for (size_t i : requesters_) {
    Driver& d = drivers_[i];
    const int connector = d.path[1];
    if (!SignalAllows(i, t_s)) continue;
    const bool conflict =
        AnyConflictTaken(conflicts_[static_cast<size_t>(connector)], connector_holders_, blocked_);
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
  const Lane& lane = town_.lane(drivers_[i].path[0]);
  const Junction& junction = town_.junction(lane.junction_id);
  if (junction.traffic_light < 0) return true;
  const TrafficLight& light = town_.traffic_light(junction.traffic_light);
  return SignalAllowsEntry(light.StateFor(lane.id, t_s), status_[i].speed_mps,
                           DistanceToStopLine(i), idm_.comfort_decel_mps2);
}

bool Traffic::MustStopAtLine(size_t i) const {
  const Driver& d = drivers_[i];
  if (d.ignore_junctions) return false;
  const Lane& lane = town_.lane(d.path[0]);
  return lane.kind == LaneKind::kRoad && lane.junction_id >= 0 && d.path.size() > 1 &&
         d.granted_connector != d.path[1];
}

}  // namespace jointsim::sim

#include "sim/traffic/junction_reservation.h"

#include <algorithm>

#include "core/oriented_box.h"
#include "sim/traffic/idm.h"

namespace jointsim::sim {
namespace {

// Centre poses of a vehicle of length L driving through a connector, from when its front
// reaches the stop line to when its rear leaves the junction, every kSweepStepM.
std::vector<core::OrientedBox> SweptBoxes(const Town& town, const Lane& connector, double length_m,
                                          double width_m) {
  std::vector<core::OrientedBox> boxes;
  const Lane& before = town.lane(connector.predecessors.front());
  const Lane& after = town.lane(connector.successors.front());
  const auto add = [&](const core::Polyline& line, double s) {
    boxes.push_back({line.PointAt(s), line.HeadingAt(s), length_m, width_m});
  };
  const double half = 0.5 * length_m;
  for (double s = std::max(0.0, before.centre.length() - half); s < before.centre.length();
       s += kSweepStepM)
    add(before.centre, s);
  for (double s = 0.0; s < connector.centre.length(); s += kSweepStepM) add(connector.centre, s);
  for (double s = 0.0; s <= std::min(half, after.centre.length()); s += kSweepStepM)
    add(after.centre, s);
  return boxes;
}

bool AnyOverlap(const std::vector<core::OrientedBox>& a, const std::vector<core::OrientedBox>& b) {
  for (const auto& x : a) {
    for (const auto& y : b) {
      // Bounding-circle pre-check: half the sum of lengths plus half the sum of widths bounds
      // the centre distance of any two touching boxes.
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
      swept.push_back(SweptBoxes(town, town.lane(c), length_m, width_m));
    }
    for (size_t i = 0; i < junction.connectors.size(); ++i) {
      for (size_t j = i + 1; j < junction.connectors.size(); ++j) {
        const Lane& a = town.lane(junction.connectors[i]);
        const Lane& b = town.lane(junction.connectors[j]);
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

double JunctionRequestRangeM(const IdmConfig& idm, double speed_mps) {
  return std::max(kMinRequestRangeM, IdmDesiredGap(idm, speed_mps, speed_mps) + kRequestMarginM);
}

bool SignalAllowsEntry(SignalState state, double speed_mps, double distance_to_line_m,
                       double comfort_decel_mps2) {
  switch (state) {
    case SignalState::kGreen:
      return true;
    case SignalState::kRed:
      return false;
    case SignalState::kYellow: {
      const double dist = std::max(distance_to_line_m, kMinStopDistanceM);
      return speed_mps * speed_mps / (2.0 * dist) > comfort_decel_mps2;
    }
  }
  return false;
}

bool AnyConflictTaken(const std::vector<int>& conflicts, const std::vector<int>& holders,
                      const std::vector<int>& blocked) {
  for (int other : conflicts) {
    const auto o = static_cast<size_t>(other);
    if (holders[o] > 0 || blocked[o] != 0) return true;
  }
  return false;
}

bool ExitRoomSuffices(double free_m, double length_m, double min_gap_m) {
  return free_m >= length_m + min_gap_m + kExitMarginM;
}

}  // namespace jointsim::sim

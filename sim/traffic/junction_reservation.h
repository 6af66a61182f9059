#pragma once
// Junction reservation, the parts that remember nothing: which connector lanes may not be used
// at the same time, when a driver asks for its connector, whether its light lets it go, and
// whether a conflicting connector is taken. Traffic (traffic_junctions.cpp) keeps the grants.

#include <vector>

#include "sim/town/town.h"
#include "sim/traffic/traffic_config.h"

namespace jointsim::sim {

/// Footprints are sampled this often along a connector's swept path, m: well below the
/// narrowest vehicle's width, so consecutive footprints overlap and no contact falls between.
constexpr double kSweepStepM = 0.5;

/// Per lane: the connectors of the same junction that may not be used at the same time as it —
/// the town's centre-line conflicts plus every pair on which footprints of the given size,
/// swept from stop line to exit, can touch. Connectors from the same incoming lane never
/// conflict (their drivers follow each other).
std::vector<std::vector<int>> ConnectorConflicts(const Town& town, double length_m, double width_m);

/// A driver asks for its connector once its stop line is this close, m (bumper to line): the
/// IDM's desired gap to a standing obstacle at its speed (the range in which the line starts to
/// bind) plus kRequestMarginM, and never less than kMinRequestRangeM.
double JunctionRequestRangeM(const IdmConfig& idm, double speed_mps);
/// 10 m beyond the desired gap: the grant is decided before the line's IDM term brakes much,
/// so a driver with a free junction never brakes for the line at all.
constexpr double kRequestMarginM = 10.0;
/// 15 m (about three car lengths): a slow driver, whose desired gap is near s0, still asks
/// before it has crept up to the line.
constexpr double kMinRequestRangeM = 15.0;

/// Whether the light lets a driver at distance_to_line_m and speed_mps enter: green yes, red
/// no, yellow only when stopping would take more than the comfortable deceleration
/// (v^2 / (2 d) > b), the distance floored at kMinStopDistanceM.
bool SignalAllowsEntry(SignalState state, double speed_mps, double distance_to_line_m,
                       double comfort_decel_mps2);
/// 1 cm: a driver at (or past) its line on yellow goes on instead of dividing by zero.
constexpr double kMinStopDistanceM = 0.01;

/// Whether any of the conflicts (lane ids) is held (holders > 0) or waited for by an earlier
/// requester (blocked != 0); holders and blocked are indexed by lane id.
bool AnyConflictTaken(const std::vector<int>& conflicts, const std::vector<int>& holders,
                      const std::vector<int>& blocked);

/// Whether free_m of exit lane (after space promised to others) takes a vehicle of length_m
/// with the standstill gap min_gap_m and kExitMarginM to spare.
bool ExitRoomSuffices(double free_m, double length_m, double min_gap_m);
/// 1 m beyond the standstill gap, so a granted driver never stops with its rear in the junction.
constexpr double kExitMarginM = 1.0;

}  // namespace jointsim::sim

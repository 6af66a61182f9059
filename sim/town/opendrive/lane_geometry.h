#pragma once
// Private to sim/town: lane borders of an OpenDRIVE road (laneOffset, width or border cubics)
// and the adaptive sampling of a lane section into stations along s.

#include <vector>

#include "sim/town/opendrive/odr_map.h"
#include "sim/town/opendrive/reference_line.h"

namespace jointsim::sim::opendrive {

/// One lane across the road at some s: its borders as lateral offsets t (left positive).
struct LaneSpan {
  int id = 0;
  LaneType type = LaneType::kNone;
  double inner_t_m = 0.0;  ///< the border towards lane 0
  double outer_t_m = 0.0;
  double centre_t_m() const { return 0.5 * (inner_t_m + outer_t_m); }
  double width_m() const { return std::abs(outer_t_m - inner_t_m); }
};

/// Borders of every non-centre lane of section k at s (s within the section), right lanes
/// from -1 outwards, then left lanes from 1 outwards. Lane 0 lies at laneOffset(s).
std::vector<LaneSpan> LaneSpansAt(const Road& road, size_t k, double s);

/// A sampled lane section: stations along s with the reference point, every lane's borders
/// and the elevation at each.
struct SectionSamples {
  std::vector<double> s;
  std::vector<RefPoint> ref;
  std::vector<std::vector<LaneSpan>> spans;
  std::vector<double> z_m;
};

struct SamplingConfig {
  double max_step_m = 1.0;      ///< stations at most this far apart along s
  double chord_error_m = 0.02;  ///< every lane centre and border within this of its chords
};

/// Stations at the section's ends, at every geometry, laneOffset and width record inside it,
/// at most max_step_m apart, and bisected until each lane centre and border midpoint lies
/// within chord_error_m of the chord between its neighbours.
SectionSamples SampleSection(const Road& road, size_t k, const SamplingConfig& config);

}  // namespace jointsim::sim::opendrive

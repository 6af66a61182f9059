#pragma once
// Private to sim/town: a Town from an OpenDRIVE map (TownConfig::opendrive).

#include <filesystem>
#include <string>

#include "sim/town/town.h"

namespace jointsim::sim::opendrive {

/// The map's path: absolute as written, else relative to the repository root.
std::filesystem::path ResolveMapPath(const std::string& path);

/// Parses config.opendrive and builds its Town: lanes sampled from the lane borders, junction
/// connectors with their conflicts, lights from signals, meshes and decorations.
/// Throws MapError (`FILE:LINE: what`) for a map that cannot be used.
Town BuildOpenDriveTown(const TownConfig& config);

/// Every link between driving lanes the map states (inside roads, across road links, through
/// junction connections), and the largest distance from the end of one lane, as sampled, to
/// the start of the next.
struct LinkGaps {
  int links = 0;
  double largest_gap_m = 0.0;
};
LinkGaps MeasureLinkGaps(const TownConfig& config);

}  // namespace jointsim::sim::opendrive

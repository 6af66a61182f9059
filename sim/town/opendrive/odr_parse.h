#pragma once
// Private to sim/town: reads an OpenDRIVE file with pugixml into opendrive::Map.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/town/opendrive/odr_map.h"

namespace jointsim::sim::opendrive {

/// A map that cannot be used: the message reads `FILE:LINE: what` (or `FILE: what` when there
/// is no line, e.g. a missing file).
class MapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses and checks the file: malformed XML, a missing or unparsable attribute, an unsupported
/// geometry, a link to a road or junction that does not exist, a road of zero length and a
/// negative lane width throw MapError; recoverable oddities go to Map::warnings.
Map ParseOpenDrive(const std::filesystem::path& file);

/// The same from text in memory (tests); `file` only names it in messages.
Map ParseOpenDriveText(const std::string& text, const std::string& file);

}  // namespace jointsim::sim::opendrive

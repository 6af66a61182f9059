#pragma once
// Which ticks' clouds `jointsim run --save-clouds LIST` writes, and where.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace jointsim::sim {

/// A set of ticks: `all`, or a comma list of ticks and inclusive ranges ("0,100,200-210").
struct TickSelection {
  bool all = false;
  std::vector<std::pair<int64_t, int64_t>> ranges;  ///< inclusive [first, last], as written

  bool empty() const { return !all && ranges.empty(); }
  bool Contains(int64_t tick) const;
};

/// Parses a --save-clouds value. Throws std::invalid_argument naming the bad item for an empty
/// list or item, a non-number, a negative tick or a range whose end is before its start.
TickSelection ParseTickSelection(const std::string& text);

/// out_dir/clouds/frame_<tick, 6 digits>: the stem SaveCloud adds .pcd and .bin to.
std::filesystem::path CloudFrameStem(const std::filesystem::path& out_dir, int64_t tick);

}  // namespace jointsim::sim

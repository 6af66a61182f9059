#include "sim/sensing/save_clouds.h"

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string_view>

namespace jointsim::sim {
namespace {

int64_t ParseTick(std::string_view text, std::string_view item) {
  int64_t tick = -1;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), tick);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || tick < 0) {
    throw std::invalid_argument("--save-clouds: '" + std::string(item) +
                                "' is not a tick (an integer >= 0), a range A-B or 'all'");
  }
  return tick;
}

}  // namespace

bool TickSelection::Contains(int64_t tick) const {
  if (all) return true;
  for (const auto& [first, last] : ranges) {
    if (tick >= first && tick <= last) return true;
  }
  return false;
}

TickSelection ParseTickSelection(const std::string& text) {
  TickSelection selection;
  if (text == "all") {
    selection.all = true;
    return selection;
  }
  if (text.empty()) throw std::invalid_argument("--save-clouds: empty list");
  std::string_view rest = text;
  while (true) {
    const size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const size_t dash = item.find('-');
    const int64_t first = ParseTick(item.substr(0, dash), item);
    const int64_t last =
        dash == std::string_view::npos ? first : ParseTick(item.substr(dash + 1), item);
    if (last < first) {
      throw std::invalid_argument("--save-clouds: range '" + std::string(item) +
                                  "' ends before it starts");
    }
    selection.ranges.emplace_back(first, last);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return selection;
}

std::filesystem::path CloudFrameStem(const std::filesystem::path& out_dir, int64_t tick) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld", static_cast<long long>(tick));
  return out_dir / "clouds" / name;
}

}  // namespace jointsim::sim

#pragma once
// Private to sim/town: the presets as abstract road networks plus what their decoration needs.

#include <string>
#include <vector>

#include "sim/town/road_network.h"

namespace jointsim::sim::town_detail {

enum class DecorStyle { kCountry, kDowntown, kSparse, kRing, kStadium };

/// The blocks of a grid town: road lines at xs (vertical roads) and ys (horizontal roads).
struct GridLayout {
  std::vector<double> xs, ys;
  std::vector<double> column_half_width_m;  ///< per xs entry
  std::vector<double> row_half_width_m;     ///< per ys entry
};

struct Preset {
  NetworkSpec network;
  GridLayout grid;  ///< empty for the ring and stadium
  DecorStyle style = DecorStyle::kSparse;
};

/// Throws std::invalid_argument naming the preset when it is unknown.
Preset MakePreset(const std::string& name);

}  // namespace jointsim::sim::town_detail

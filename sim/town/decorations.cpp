// Buildings, fences and trees: inside the blocks of grid towns, in the infield of circuits.
// Everything stands behind the sidewalks (the block rectangle starts 0.5 m behind them), so
// nothing reaches into a lane.

#include <algorithm>
#include <cmath>

#include "core/pose2.h"
#include "sim/town/geometry.h"

namespace jointsim::sim::town_detail {
namespace {

using Eigen::Vector2d;

constexpr double kFenceHalfThicknessM = 0.05;
constexpr double kFenceHeightM = 1.2;
constexpr double kHalfPi = 0.5 * core::kPi;

struct Block {
  double x0, y0, x1, y1;  ///< usable rectangle behind the sidewalks
};

/// A fence from a to b along x (horizontal) or y.
void AddFence(const Vector2d& a, const Vector2d& b, MeshSet* meshes, Town* town) {
  const double half_length = 0.5 * (b - a).norm();
  if (half_length < 0.2) return;
  const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
  AddBoxObstacle(SemanticClass::kFence, 0.5 * (a + b), yaw, half_length, kFenceHalfThicknessM,
                 kFenceHeightM, meshes, town);
}

/// One row of country plots facing a road: front fence with a gate, side fences, a house set
/// back from the front, trees in the back garden. front_y is the fenced edge, back_y the middle.
void AddPlotRow(const Block& b, double front_y, double back_y, DecorRng* rng, MeshSet* meshes,
                Town* town) {
  const double dir = back_y > front_y ? 1.0 : -1.0;  // from the road into the block
  const int plots = std::max(1, static_cast<int>(std::lround((b.x1 - b.x0) / 16.0)));
  const double width = (b.x1 - b.x0) / plots;
  for (int k = 0; k < plots; ++k) {
    const double px0 = b.x0 + k * width, px1 = px0 + width, pc = 0.5 * (px0 + px1);
    AddFence({px0, front_y}, {pc - 1.5, front_y}, meshes, town);  // 3 m gate in the middle
    AddFence({pc + 1.5, front_y}, {px1, front_y}, meshes, town);
    AddFence({px0, front_y + dir * 0.2}, {px0, back_y}, meshes, town);
    if (k + 1 == plots) AddFence({px1, front_y + dir * 0.2}, {px1, back_y}, meshes, town);
    const double half_l = rng->Uniform(4.0, std::min(5.5, 0.5 * width - 1.5));
    const double half_w = rng->Uniform(3.5, 4.5);
    const double ridge = rng->Uniform(6.0, 10.0);
    const Vector2d house(pc + rng->Uniform(-1.0, 1.0), front_y + dir * (6.0 + half_w));
    AddHouse(house, 0.0, half_l, half_w, ridge - rng->Uniform(2.0, 3.0), ridge,
             &(*meshes)[SemanticClass::kBuilding]);
    Footprint f;
    f.semantic = SemanticClass::kBuilding;
    f.centre = house;
    f.half_length_m = half_l;
    f.half_width_m = half_w;
    town->footprints.push_back(f);
    const double garden0 = front_y + dir * (6.0 + 2.0 * half_w + 3.0), garden1 = back_y - dir * 2.5;
    if (std::abs(garden1 - garden0) < 2.0) continue;
    const int trees = rng->Uniform(0.0, 1.0) < 0.5 ? 1 : 2;
    for (int t = 0; t < trees; ++t) {
      AddTree({rng->Uniform(px0 + 2.5, px1 - 2.5),
               rng->Uniform(std::min(garden0, garden1), std::max(garden0, garden1))},
              rng, meshes, town);
    }
  }
}

void AddCountryBlock(const Block& b, DecorRng* rng, MeshSet* meshes, Town* town) {
  const double mid = 0.5 * (b.y0 + b.y1);
  AddPlotRow(b, b.y0, mid - 0.1, rng, meshes, town);
  AddPlotRow(b, b.y1, mid + 0.1, rng, meshes, town);
  AddFence({b.x0, mid}, {b.x1, mid}, meshes, town);
}

/// Four tall buildings around a small courtyard, sometimes with a tree in it.
void AddDowntownBlock(const Block& b, DecorRng* rng, MeshSet* meshes, Town* town) {
  constexpr double kCourtM = 8.0;
  const double xm = 0.5 * (b.x0 + b.x1), ym = 0.5 * (b.y0 + b.y1);
  const double hx = 0.25 * (b.x1 - b.x0 - kCourtM), hy = 0.25 * (b.y1 - b.y0 - kCourtM);
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Vector2d centre(xm + sx * (0.5 * kCourtM + hx), ym + sy * (0.5 * kCourtM + hy));
      AddBoxObstacle(SemanticClass::kBuilding, centre, 0.0, hx - rng->Uniform(0.0, 1.0),
                     hy - rng->Uniform(0.0, 1.0), rng->Uniform(20.0, 60.0), meshes, town);
    }
  }
  if (rng->Uniform(0.0, 1.0) < 0.4) AddTree({xm, ym}, rng, meshes, town);
}

/// One mid-rise building and a tree at each quarter point.
void AddSparseBlock(const Block& b, DecorRng* rng, MeshSet* meshes, Town* town) {
  const Vector2d c(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1));
  AddBoxObstacle(SemanticClass::kBuilding, c, 0.0, rng->Uniform(8.0, 12.0), rng->Uniform(6.0, 9.0),
                 rng->Uniform(8.0, 15.0), meshes, town);
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      AddTree(c + Vector2d(sx * 0.35 * (b.x1 - b.x0), sy * 0.35 * (b.y1 - b.y0)), rng, meshes,
              town);
    }
  }
}

void AddGridDecorations(const Preset& preset, DecorRng* rng, MeshSet* meshes, Town* town) {
  const GridLayout& g = preset.grid;
  constexpr double kSetbackM = kSidewalkWidthM + 0.5;
  for (size_t j = 0; j + 1 < g.ys.size(); ++j) {
    for (size_t i = 0; i + 1 < g.xs.size(); ++i) {
      const Block b{g.xs[i] + g.column_half_width_m[i] + kSetbackM,
                    g.ys[j] + g.row_half_width_m[j] + kSetbackM,
                    g.xs[i + 1] - g.column_half_width_m[i + 1] - kSetbackM,
                    g.ys[j + 1] - g.row_half_width_m[j + 1] - kSetbackM};
      if (preset.style == DecorStyle::kCountry) AddCountryBlock(b, rng, meshes, town);
      if (preset.style == DecorStyle::kDowntown) AddDowntownBlock(b, rng, meshes, town);
      if (preset.style == DecorStyle::kSparse) AddSparseBlock(b, rng, meshes, town);
    }
  }
}

void AddRingDecorations(DecorRng* rng, MeshSet* meshes, Town* town) {
  AddBoxObstacle(SemanticClass::kBuilding, {0, 0}, 0.0, 10.0, 10.0, 12.0, meshes, town);
  for (int k = 0; k < 8; ++k) {
    const double a = k * core::kPi / 4.0 + core::kPi / 8.0;
    AddTree(35.0 * Vector2d(std::cos(a), std::sin(a)), rng, meshes, town);
    AddTree(78.0 * Vector2d(std::cos(a), std::sin(a)), rng, meshes, town);
  }
}

void AddStadiumDecorations(DecorRng* rng, MeshSet* meshes, Town* town) {
  for (double x = 25.0; x <= 375.0; x += 50.0) {
    AddBoxObstacle(SemanticClass::kBuilding, {x, 60.0}, 0.0, 12.0, 10.0, rng->Uniform(8.0, 15.0),
                   meshes, town);
  }
  for (double x = 20.0; x <= 380.0; x += 40.0) {
    AddTree({x, 25.0}, rng, meshes, town);
    AddTree({x, 95.0}, rng, meshes, town);
    AddTree({x, -15.0}, rng, meshes, town);
  }
}

}  // namespace

void AddDecorations(const Preset& preset, DecorRng* rng, MeshSet* meshes, Town* town) {
  switch (preset.style) {
    case DecorStyle::kRing:
      AddRingDecorations(rng, meshes, town);
      break;
    case DecorStyle::kStadium:
      AddStadiumDecorations(rng, meshes, town);
      break;
    default:
      AddGridDecorations(preset, rng, meshes, town);
  }
}

}  // namespace jointsim::sim::town_detail

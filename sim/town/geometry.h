#pragma once
// Private to sim/town: static geometry (meshes and Box2D footprints) of roads and decorations.

#include <cstdint>

#include "core/random.h"
#include "sim/town/mesh.h"
#include "sim/town/presets.h"

namespace jointsim::sim::town_detail {

/// Draws decoration sizes and positions in a fixed order from one counter-based stream, so a
/// preset always decorates identically.
class DecorRng {
 public:
  explicit DecorRng(uint64_t stream) : rng_(kSeed, core::RandomPurpose::kTownDecoration, stream) {}
  double Uniform(double lo, double hi) { return rng_.Uniform(counter_++, lo, hi); }

 private:
  static constexpr uint64_t kSeed = 20240601;
  core::CounterRng rng_;
  uint64_t counter_ = 0;
};

/// Road surfaces, junction areas, sidewalks with curbs, and poles along the sidewalks.
void AddRoadGeometry(const NetworkSpec& spec, DecorRng* rng, MeshSet* meshes, Town* town);

/// Buildings, fences and trees for the preset's style, inside the blocks or the infield.
void AddDecorations(const Preset& preset, DecorRng* rng, MeshSet* meshes, Town* town);

/// Adds the ground — everything built so far plus a margin, so the lidar never sees past it —
/// sets the town's bounds, and moves every non-empty class mesh into town->meshes.
void FinishMeshes(MeshSet* meshes, Town* town);

// Solids that also get a footprint.
void AddBoxObstacle(SemanticClass semantic, const Eigen::Vector2d& centre, double yaw_rad,
                    double half_length_m, double half_width_m, double height_m, MeshSet* meshes,
                    Town* town);
void AddPole(const Eigen::Vector2d& centre, double height_m, MeshSet* meshes, Town* town);
void AddTree(const Eigen::Vector2d& centre, DecorRng* rng, MeshSet* meshes, Town* town);

}  // namespace jointsim::sim::town_detail

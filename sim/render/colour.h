#pragma once
// Colours of everything drawn: the lidar colour maps (height ramp, semantic labels), the town's
// classes in each view, the vehicles, and the overlays' fixed colours (DESIGN.md "Rendering":
// ground truth green, perceived red, velocity extension orange, path blue, collision-free path
// cyan). 8-bit sRGB throughout.

#include <array>
#include <cstdint>

#include "sim/render/render_config.h"
#include "sim/town/town.h"

namespace jointsim::sim {

struct Rgba {
  uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

namespace colours {
constexpr Rgba kBevBackground{13, 17, 23};
constexpr Rgba kSky{172, 196, 220};
constexpr Rgba kGroundTruth{40, 220, 90};
constexpr Rgba kPerceived{240, 40, 40};
constexpr Rgba kVelocityExtension{255, 150, 30};
constexpr Rgba kPath{40, 100, 255};
constexpr Rgba kCollisionFreePath{0, 230, 230};
constexpr Rgba kBlocking{255, 220, 0};
constexpr Rgba kEgo{245, 245, 245};
constexpr Rgba kBevVehicle{120, 130, 142};
constexpr Rgba kText{235, 238, 242};
constexpr Rgba kPanel{0, 0, 0, 160};
}  // namespace colours

/// The height ramp's span: points at or below z_min are blue, at or above z_max red.
constexpr double kHeightRampMinM = -0.5;
constexpr double kHeightRampMaxM = 3.0;

/// Google's Turbo colour map at t in [0, 1] (clamped): dark blue, blue, cyan, green, yellow,
/// orange, red. The polynomial fit by Ruofei Du (2019).
Rgba TurboColour(double t);
/// A lidar point's colour by its height above the ground.
Rgba HeightColour(double z_m);
/// A lidar point's colour by the class it hit.
Rgba LabelColour(SemanticClass semantic);
/// A town mesh's colour in a view (dim on the bird's-eye view, where the lidar stands out).
Rgba MeshColour(SemanticClass semantic, RenderView view);
/// A vehicle's body colour in the chase view: the ego white, others from a palette by id.
Rgba VehicleColour(int actor_id, bool ego);
/// A traffic light's colour.
Rgba SignalColour(SignalState state);

}  // namespace jointsim::sim

#pragma once
// The renderer's parameters (the scenario's `render:` block, DESIGN.md "Rendering"). Frames are
// drawn off-screen (OSMesa, llvmpipe) every `every_ticks` ticks and written as PNG.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/common/enum_names.h"

namespace jointsim::sim {

enum class RenderView : uint8_t {
  kBev,    ///< bird's-eye view, orthographic, the ego's heading up
  kChase,  ///< perspective camera behind and above the ego
};
/// "bev", "chase": the name in `render.views` and in the frame files.
inline constexpr std::array<EnumName<RenderView>, 2> kRenderViewNames = {
    {{RenderView::kBev, "bev"}, {RenderView::kChase, "chase"}}};
constexpr const char* RenderViewName(RenderView view) {
  return EnumNameOf(kRenderViewNames, view).data();  // literals: NUL-terminated
}

enum class PointColouring : uint8_t {
  kHeight,  ///< by height above the ground (a blue-to-red ramp)
  kLabel,   ///< by the semantic class the ray hit (ground truth)
};
/// The names in `render.points`.
inline constexpr std::array<EnumName<PointColouring>, 2> kPointColouringNames = {
    {{PointColouring::kHeight, "height"}, {PointColouring::kLabel, "label"}}};

/// Bird's-eye view: ego frame x forward is up in the image, y left is left.
struct BevViewConfig {
  double metres_per_pixel = 0.1;  ///< 1280 x 720 px cover 128 m x 72 m
  double centre_ahead_m = 0.0;    ///< the image centre lies this far ahead of the ego
};

/// Chase camera: behind and above the ego, looking at a point ahead of it.
struct ChaseViewConfig {
  double distance_m = 10.0;    ///< behind the ego's centre, along its heading
  double height_m = 5.0;       ///< above the ground
  double look_ahead_m = 8.0;   ///< the camera looks at the ground this far ahead of the ego ...
  double look_height_m = 1.0;  ///< ... at this height
  double fov_deg = 60.0;       ///< vertical field of view
};

struct RenderConfig {
  bool enabled = false;  ///< a `render:` block turns it on (unless `enabled: false`); --render too
  int every_ticks = 10;  ///< a frame of every view on ticks 0, N, 2N, ... (YAML `every`)
  int width_px = 1280;
  int height_px = 720;
  std::vector<RenderView> views = {RenderView::kBev, RenderView::kChase};
  PointColouring points = PointColouring::kHeight;
  double point_size_px = 2.0;  ///< lidar points, square
  int samples = 4;             ///< multisample anti-aliasing: 1 (off), 2 or 4
  bool video = true;           ///< frames/<view>.mp4 when ffmpeg is installed
  bool overlay = true;         ///< the text panel (and on the bird's-eye view legend and scale)
  BevViewConfig bev;
  ChaseViewConfig chase;
};

}  // namespace jointsim::sim

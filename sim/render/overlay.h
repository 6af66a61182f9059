#pragma once
// The text and legend drawn into a frame after read-back: stb_easy_font's segment font
// (libstb-dev), its quads filled on the CPU at an integer scale, on translucent panels.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/render/image.h"
#include "sim/render/render_config.h"
#include "sim/render/scene_frame.h"

namespace jointsim::sim {

/// Text sizes in pixels at a scale (the font's cell is 6 x 12 units; capitals are 7 tall).
int TextWidthPx(std::string_view text, int scale);
int TextLineHeightPx(int scale);

/// One line of text with its top-left corner at (x, y). Pixels off the image are dropped.
void DrawText(Image* image, int x, int y, std::string_view text, int scale, Rgba colour);

/// Lines of text on a translucent panel whose top-left corner is at (x, y).
void DrawTextPanel(Image* image, int x, int y, std::span<const std::string> lines, int scale);

struct LegendEntry {
  std::string label;
  Rgba colour;
};
/// A column of colour swatches and labels on a panel whose bottom-left corner is at (x, y).
void DrawLegend(Image* image, int x, int y, std::span<const LegendEntry> entries, int scale);

/// A bar of a round length (1, 2, 5, 10, 20, 50 ... m) near 100 px long at scale 1, labelled,
/// with its bottom-right corner at (x, y).
void DrawScaleBar(Image* image, int x, int y, double metres_per_pixel, int scale);

/// The overlay's lines for a frame: time and tick, ego and target speed, speed case and the gap
/// to the lead (or to the vehicle blocking the path), a red light, the lidar's figures.
std::vector<std::string> StatusLines(const SceneFrame& frame, RenderView view);

/// The bird's-eye view's legend; perceived boxes, points and the planner's drawings only when
/// the run has them.
std::vector<LegendEntry> BevLegend(PointColouring points, bool perceived, bool cloud,
                                   bool planner = true);

/// A text scale that reads well at this image height (1 up to 360 px, 2 at 720 px, ...).
int OverlayScale(int height_px);

}  // namespace jointsim::sim

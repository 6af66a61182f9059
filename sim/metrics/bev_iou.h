#pragma once
// Bird's-eye-view intersection over union of two rotated rectangles (METRICS.md "IoU").

#include "core/oriented_box.h"

namespace jointsim::sim {

/// Area of the intersection of two boxes: box a clipped by each edge of box b
/// (Sutherland-Hodgman; both are convex), then the shoelace formula.
double BoxIntersectionArea(const core::OrientedBox& a, const core::OrientedBox& b);

/// intersection / (area a + area b - intersection); 0 for disjoint boxes.
double BevIoU(const core::OrientedBox& a, const core::OrientedBox& b);

}  // namespace jointsim::sim

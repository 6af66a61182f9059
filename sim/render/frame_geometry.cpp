#include "sim/render/frame_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/oriented_box.h"
#include "planning/bounding_lines.h"

namespace jointsim::sim {
namespace {

constexpr double kMinExtensionM = 0.1;  // slower obstacles show no extension
constexpr Rgba kPathRim{5, 8, 12, 200};
constexpr double kSignalHeadHeightM = 3.2;
constexpr double kSignalHeadHalfM = 0.2;
constexpr double kSignalPoleHalfM = 0.05;
constexpr Rgba kSignalPole{60, 62, 66};

// Ego-frame points into the world frame; `scratch` keeps its capacity.
std::span<const Eigen::Vector2d> ToWorld(const core::Pose2& T_world_ego,
                                         std::span<const Eigen::Vector2d> points_ego,
                                         std::vector<Eigen::Vector2d>* scratch) {
  scratch->clear();
  for (const Eigen::Vector2d& p : points_ego) scratch->push_back(T_world_ego * p);
  return *scratch;
}

void AddSignals(const SceneFrame& frame, const OverlayStyle& style, OverlayGeometry* out) {
  for (const FrameSignal& s : frame.signals) {
    const Eigen::Vector2d along(std::cos(s.heading_rad), std::sin(s.heading_rad));
    const Eigen::Vector2d left(-along.y(), along.x());
    const Eigen::Vector2d centre = s.stop_centre_world - 0.5 * style.stop_line_width_m * along;
    const Eigen::Vector2d line[2] = {centre - 0.5 * s.lane_width_m * left,
                                     centre + 0.5 * s.lane_width_m * left};
    AppendBand(line, style.stop_line_width_m, style.z_m, SignalColour(s.state), &out->under_points);
    if (!style.signal_heads) continue;
    const Eigen::Vector2d head = s.stop_centre_world - 0.5 * s.lane_width_m * left;
    const Eigen::Vector3d c(head.x(), head.y(), kSignalHeadHeightM);
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(kSignalHeadHalfM);
    AppendSolidBox(c - half, c + half, SignalColour(s.state), &out->under_points);
    const Eigen::Vector3d pole(kSignalPoleHalfM, kSignalPoleHalfM, 0.0);
    AppendSolidBox({head.x() - pole.x(), head.y() - pole.y(), 0.0},
                   {head.x() + pole.x(), head.y() + pole.y(), c.z() - kSignalHeadHalfM},
                   kSignalPole, &out->under_points);
  }
}

void AddTruthBoxes(const SceneFrame& frame, const OverlayStyle& style, OverlayGeometry* out) {
  for (const FrameVehicle& v : frame.vehicles) {
    if (v.ego || v.model == nullptr) continue;
    core::OrientedBox box;
    box.centre = v.T_world_vehicle.translation();
    box.yaw_rad = v.T_world_vehicle.yaw_rad;
    box.length_m = v.model->length_m;
    box.width_m = v.model->width_m;
    const auto corners = box.Corners();
    AppendOutline(corners, style.box_width_m, style.z_m, colours::kGroundTruth, &out->over_points);
  }
}

// The blocking obstacle's wide yellow outline, drawn first so the boxes stay visible over it.
void AddBlockingHalo(const SceneFrame& frame, const OverlayStyle& style, OverlayGeometry* out) {
  const int b = frame.blocking_obstacle;
  if (b < 0 || b >= static_cast<int>(frame.planner_obstacles.size())) return;
  const core::Obstacle& o = frame.planner_obstacles[static_cast<size_t>(b)];
  AppendOutline(BoxCornersWorld(frame.T_world_ego, o.box), style.blocking_width_m, style.z_m,
                colours::kBlocking, &out->over_points);
}

// A yellow square where the path first meets the blocking obstacle's bounds.
void AddBlockingPoint(const SceneFrame& frame, const OverlayStyle& style, OverlayGeometry* out) {
  if (frame.blocking_obstacle < 0) return;
  const Eigen::Vector2d p = frame.T_world_ego * frame.blocking_point_ego;
  const double h = 0.75 * style.blocking_width_m;
  const Eigen::Vector2d square[4] = {p + Eigen::Vector2d(-h, -h), p + Eigen::Vector2d(h, -h),
                                     p + Eigen::Vector2d(h, h), p + Eigen::Vector2d(-h, h)};
  AppendFilledPolygon(square, style.z_m, colours::kBlocking, &out->over_points);
}

void AddObstacles(const SceneFrame& frame, const OverlayStyle& style, OverlayGeometry* out,
                  std::vector<Eigen::Vector2d>* scratch) {
  const core::Pose2& T = frame.T_world_ego;
  for (const core::Obstacle& o : frame.perceived) {
    AppendOutline(BoxCornersWorld(T, o.box), style.box_width_m, style.z_m, colours::kPerceived,
                  &out->over_points);
  }
  for (const core::Obstacle& o : frame.planner_obstacles) {
    const planning::ExtendedBound bound = planning::MakeExtendedBound(o, frame.t_est_s);
    if (bound.extension.norm() < kMinExtensionM) continue;
    const auto outline = VelocityExtensionEgo(bound);
    AppendBand(ToWorld(T, outline, scratch), style.extension_width_m, style.z_m,
               colours::kVelocityExtension, &out->over_points);
  }
}

}  // namespace

OverlayStyle BevOverlayStyle(double metres_per_pixel) {
  OverlayStyle s;
  const double px = metres_per_pixel;
  s.box_width_m = 2.0 * px;
  s.extension_width_m = 2.0 * px;
  s.blocking_width_m = 6.0 * px;
  s.path_width_m = 5.0 * px;
  s.collision_free_width_m = 2.0 * px;
  s.path_outline_m = 1.0 * px;
  s.stop_line_width_m = std::max(0.5, 4.0 * px);
  s.z_m = 0.0;
  return s;
}

OverlayStyle ChaseOverlayStyle() {
  OverlayStyle s;
  s.box_width_m = 0.12;
  s.extension_width_m = 0.12;
  s.blocking_width_m = 0.3;
  s.path_width_m = 0.45;
  s.collision_free_width_m = 0.2;
  s.stop_line_width_m = 0.5;
  s.z_m = 0.04;  // over the road surface (0.01 m), under the sidewalks (0.15 m)
  s.truth_boxes = false;
  s.signal_heads = true;
  return s;
}

void BuildOverlay(const SceneFrame& frame, const OverlayStyle& style, OverlayGeometry* out) {
  out->clear();
  std::vector<Eigen::Vector2d>* scratch = &out->scratch_world;
  AddSignals(frame, style, out);
  AddBlockingHalo(frame, style, out);
  if (style.truth_boxes) AddTruthBoxes(frame, style, out);
  AddObstacles(frame, style, out, scratch);
  AddBlockingPoint(frame, style, out);
  const core::Pose2& T = frame.T_world_ego;
  const auto path = ToWorld(T, frame.path_ego, scratch);
  if (style.path_outline_m > 0.0) {
    AppendBand(path, style.path_width_m + 2.0 * style.path_outline_m, style.z_m, kPathRim,
               &out->over_points);
  }
  AppendBand(path, style.path_width_m, style.z_m, colours::kPath, &out->over_points);
  AppendBand(ToWorld(T, frame.collision_free_path_ego, scratch), style.collision_free_width_m,
             style.z_m, colours::kCollisionFreePath, &out->over_points);
}

}  // namespace jointsim::sim

#include "sim/render/primitives.h"

#include <Eigen/Geometry>

namespace jointsim::sim {
namespace {

void PushQuad(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
              const Eigen::Vector2d& d, double z_m, Rgba colour, std::vector<ColourVertex>* out) {
  const auto z = static_cast<float>(z_m);
  const auto v = [&](const Eigen::Vector2d& p) {
    return ColourVertex{static_cast<float>(p.x()), static_cast<float>(p.y()), z, colour};
  };
  out->insert(out->end(), {v(a), v(b), v(c), v(a), v(c), v(d)});
}

void PushSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double width_m, double z_m,
                 Rgba colour, std::vector<ColourVertex>* out) {
  const Eigen::Vector2d d = q - p;
  const double length = d.norm();
  if (length < 1e-9) return;
  const Eigen::Vector2d t = d / length * (0.5 * width_m);
  const Eigen::Vector2d n(-t.y(), t.x());
  const Eigen::Vector2d a = p - t, b = q + t;
  PushQuad(a - n, b - n, b + n, a + n, z_m, colour, out);
}

}  // namespace

void AppendFlatShaded(const std::vector<Eigen::Vector3f>& vertices,
                      const std::vector<std::array<uint32_t, 3>>& triangles,
                      std::vector<MeshVertex>* out) {
  out->reserve(out->size() + 3 * triangles.size());
  for (const auto& t : triangles) {
    const Eigen::Vector3f& a = vertices[t[0]];
    const Eigen::Vector3f& b = vertices[t[1]];
    const Eigen::Vector3f& c = vertices[t[2]];
    Eigen::Vector3f n = (b - a).cross(c - a);
    const float norm = n.norm();
    n = norm > 1e-12f ? Eigen::Vector3f(n / norm) : Eigen::Vector3f::UnitZ();
    for (const Eigen::Vector3f* p : {&a, &b, &c})
      out->push_back({p->x(), p->y(), p->z(), n.x(), n.y(), n.z()});
  }
}

void AppendBand(std::span<const Eigen::Vector2d> points_world, double width_m, double z_m,
                Rgba colour, std::vector<ColourVertex>* out) {
  for (size_t i = 0; i + 1 < points_world.size(); ++i)
    PushSegment(points_world[i], points_world[i + 1], width_m, z_m, colour, out);
}

void AppendOutline(std::span<const Eigen::Vector2d> polygon_world, double width_m, double z_m,
                   Rgba colour, std::vector<ColourVertex>* out) {
  const size_t n = polygon_world.size();
  if (n < 2) return;
  for (size_t i = 0; i < n; ++i)
    PushSegment(polygon_world[i], polygon_world[(i + 1) % n], width_m, z_m, colour, out);
}

void AppendFilledPolygon(std::span<const Eigen::Vector2d> polygon_world, double z_m, Rgba colour,
                         std::vector<ColourVertex>* out) {
  const auto z = static_cast<float>(z_m);
  const auto v = [&](const Eigen::Vector2d& p) {
    return ColourVertex{static_cast<float>(p.x()), static_cast<float>(p.y()), z, colour};
  };
  for (size_t i = 1; i + 1 < polygon_world.size(); ++i) {
    out->insert(out->end(), {v(polygon_world[0]), v(polygon_world[i]), v(polygon_world[i + 1])});
  }
}

void AppendSolidBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Rgba colour,
                    std::vector<ColourVertex>* out) {
  // Corner k has x from bit 2, y from bit 1, z from bit 0 (as the lidar tests' boxes).
  const auto corner = [&](int k) {
    return ColourVertex{static_cast<float>(k & 4 ? hi.x() : lo.x()),
                        static_cast<float>(k & 2 ? hi.y() : lo.y()),
                        static_cast<float>(k & 1 ? hi.z() : lo.z()), colour};
  };
  constexpr int kQuads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : kQuads) {
    out->insert(out->end(), {corner(q[0]), corner(q[1]), corner(q[2]), corner(q[0]), corner(q[2]),
                             corner(q[3])});
  }
}

std::array<Eigen::Vector2d, 4> BoxCornersWorld(const core::Pose2& T_world_ego,
                                               const core::OrientedBox& box_ego) {
  std::array<Eigen::Vector2d, 4> corners = box_ego.Corners();
  for (Eigen::Vector2d& c : corners) c = T_world_ego * c;
  return corners;
}

std::array<Eigen::Vector2d, 4> VelocityExtensionEgo(const planning::ExtendedBound& bound) {
  const Eigen::Vector2d& c3 = bound.corners[2];
  const Eigen::Vector2d& c4 = bound.corners[3];
  return {c3 - bound.extension, c3, c4, c4 - bound.extension};
}

}  // namespace jointsim::sim

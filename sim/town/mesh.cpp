#include "sim/town/mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/pose2.h"

namespace jointsim::sim::town_detail {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

Vector2d Local(const Vector2d& centre, double yaw, double x, double y) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return centre + Vector2d(c * x - s * y, s * x + c * y);
}

Vector3d Lift(const Vector2d& p, double z) { return {p.x(), p.y(), z}; }

double Cross(const Vector2d& o, const Vector2d& a, const Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

void AddConvexSolid(const std::vector<Vector3d>& vertices,
                    const std::vector<std::array<uint32_t, 3>>& triangles, TriangleMesh* mesh) {
  Vector3d centroid = Vector3d::Zero();
  for (const Vector3d& v : vertices) centroid += v;
  centroid /= static_cast<double>(vertices.size());
  const auto base = static_cast<uint32_t>(mesh->vertices.size());
  for (const Vector3d& v : vertices) mesh->vertices.push_back(v.cast<float>());
  for (std::array<uint32_t, 3> t : triangles) {
    const Vector3d& a = vertices[t[0]];
    const Vector3d& b = vertices[t[1]];
    const Vector3d& c = vertices[t[2]];
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - centroid) < 0.0) std::swap(t[1], t[2]);
    mesh->triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
}

void AddPolygonPrism(const std::vector<Vector2d>& polygon, double z0_m, double z1_m,
                     TriangleMesh* mesh) {
  const auto n = static_cast<uint32_t>(polygon.size());
  std::vector<Vector3d> vertices;
  for (const Vector2d& p : polygon) vertices.push_back(Lift(p, z0_m));
  for (const Vector2d& p : polygon) vertices.push_back(Lift(p, z1_m));
  std::vector<std::array<uint32_t, 3>> triangles;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    triangles.push_back({i, j, n + j});
    triangles.push_back({i, n + j, n + i});
  }
  for (uint32_t i = 1; i + 1 < n; ++i) {
    triangles.push_back({0, i, i + 1});
    triangles.push_back({n, n + i, n + i + 1});
  }
  AddConvexSolid(vertices, triangles, mesh);
}

void AddBox(const Vector2d& centre, double yaw_rad, double half_length_m, double half_width_m,
            double z0_m, double z1_m, TriangleMesh* mesh) {
  const double l = half_length_m, w = half_width_m;
  AddPolygonPrism({Local(centre, yaw_rad, -l, -w), Local(centre, yaw_rad, l, -w),
                   Local(centre, yaw_rad, l, w), Local(centre, yaw_rad, -l, w)},
                  z0_m, z1_m, mesh);
}

void AddPrism(const Vector2d& centre, double radius_m, int sides, double z0_m, double z1_m,
              TriangleMesh* mesh) {
  std::vector<Vector2d> polygon;
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * core::kPi * i / sides;
    polygon.push_back(centre + radius_m * Vector2d(std::cos(a), std::sin(a)));
  }
  AddPolygonPrism(polygon, z0_m, z1_m, mesh);
}

void AddHouse(const Vector2d& centre, double yaw_rad, double half_length_m, double half_width_m,
              double wall_top_m, double ridge_m, TriangleMesh* mesh) {
  const double l = half_length_m, w = half_width_m;
  const std::array<Vector2d, 4> corners = {
      Local(centre, yaw_rad, -l, -w), Local(centre, yaw_rad, l, -w), Local(centre, yaw_rad, l, w),
      Local(centre, yaw_rad, -l, w)};
  std::vector<Vector3d> v;
  for (const Vector2d& c : corners) v.push_back(Lift(c, 0.0));
  for (const Vector2d& c : corners) v.push_back(Lift(c, wall_top_m));
  v.push_back(Lift(Local(centre, yaw_rad, -l, 0.0), ridge_m));  // 8
  v.push_back(Lift(Local(centre, yaw_rad, l, 0.0), ridge_m));   // 9
  AddConvexSolid(v,
                 {{0, 1, 2},
                  {0, 2, 3},  // floor
                  {0, 1, 5},
                  {0, 5, 4},
                  {2, 3, 7},
                  {2, 7, 6},  // eaves walls
                  {1, 2, 6},
                  {1, 6, 5},
                  {5, 6, 9},  // gable at +l
                  {3, 0, 4},
                  {3, 4, 7},
                  {7, 4, 8},  // gable at -l
                  {4, 5, 9},
                  {4, 9, 8},
                  {6, 7, 8},
                  {6, 8, 9}},  // roof
                 mesh);
}

void AddCrown(const Vector2d& centre, double radius_m, double z0_m, double z1_m,
              TriangleMesh* mesh) {
  constexpr uint32_t kSides = 8;
  std::vector<Vector3d> v;
  const double ring_z = z0_m + 0.4 * (z1_m - z0_m);
  for (uint32_t i = 0; i < kSides; ++i) {
    const double a = 2.0 * core::kPi * i / kSides;
    v.push_back(Lift(centre + radius_m * Vector2d(std::cos(a), std::sin(a)), ring_z));
  }
  v.push_back(Lift(centre, z0_m));  // kSides
  v.push_back(Lift(centre, z1_m));  // kSides + 1
  std::vector<std::array<uint32_t, 3>> triangles;
  for (uint32_t i = 0; i < kSides; ++i) {
    const uint32_t j = (i + 1) % kSides;
    triangles.push_back({i, j, kSides});
    triangles.push_back({i, j, kSides + 1});
  }
  AddConvexSolid(v, triangles, mesh);
}

void AddFlatPolygon(const std::vector<Vector2d>& polygon, double z_m, TriangleMesh* mesh) {
  const auto base = static_cast<uint32_t>(mesh->vertices.size());
  for (const Vector2d& p : polygon) mesh->vertices.push_back(Lift(p, z_m).cast<float>());
  // Fan triangles, each turned to face up (+z) whatever the polygon's winding.
  for (size_t i = 1; i + 1 < polygon.size(); ++i) {
    const bool ccw = Cross(polygon[0], polygon[i], polygon[i + 1]) > 0.0;
    const auto a = static_cast<uint32_t>(i), b = static_cast<uint32_t>(i + 1);
    mesh->triangles.push_back({base, base + (ccw ? a : b), base + (ccw ? b : a)});
  }
}

std::vector<Vector2d> ConvexHull(std::vector<Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Vector2d& a, const Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  std::vector<Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // lower hull
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {  // upper hull
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0.0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace jointsim::sim::town_detail

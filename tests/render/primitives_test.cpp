// Vertex builders: face normals of a closed box point outwards; bands cover their polyline at
// the stated width; box corners and velocity extensions in the right frame.

#include "sim/render/primitives.h"

#include <gtest/gtest.h>

#include "tests/lidar/lidar_scenes.h"

namespace jointsim::sim {
namespace {

TEST(Primitives, FlatShadedBoxHasOutwardFaceNormals) {
  TriangleMesh box;
  lidar_scenes::AddBox({-1, -2, 0}, {1, 2, 3}, &box);
  std::vector<MeshVertex> vertices;
  AppendFlatShaded(box.vertices, box.triangles, &vertices);
  ASSERT_EQ(vertices.size(), 36u);
  const Eigen::Vector3f centre(0, 0, 1.5);
  for (size_t i = 0; i < vertices.size(); i += 3) {
    const MeshVertex& v = vertices[i];
    const Eigen::Vector3f n(v.nx, v.ny, v.nz), p(v.x, v.y, v.z);
    EXPECT_NEAR(n.norm(), 1.0f, 1e-6f);
    EXPECT_GT(n.dot(p - centre), 0.0f) << "face " << i / 3;
    for (size_t k = 1; k < 3; ++k) {  // one normal per face
      EXPECT_EQ(vertices[i + k].nx, v.nx);
      EXPECT_EQ(vertices[i + k].nz, v.nz);
    }
  }
}

TEST(Primitives, DegenerateFacesGetAnUpNormal) {
  const std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<MeshVertex> vertices;
  AppendFlatShaded(points, {{{0, 1, 2}}}, &vertices);
  ASSERT_EQ(vertices.size(), 3u);
  EXPECT_EQ(vertices[0].nz, 1.0f);
}

TEST(Primitives, BandCoversThePolylineAtItsWidth) {
  const std::vector<Eigen::Vector2d> line = {{0, 0}, {10, 0}, {10, 5}};
  std::vector<ColourVertex> out;
  AppendBand(line, 0.4, 0.05, colours::kPath, &out);
  ASSERT_EQ(out.size(), 12u);  // two quads
  float min_y = 1e9f, max_y = -1e9f, min_x = 1e9f;
  for (size_t i = 0; i < 6; ++i) {
    min_y = std::min(min_y, out[i].y);
    max_y = std::max(max_y, out[i].y);
    min_x = std::min(min_x, out[i].x);
    EXPECT_EQ(out[i].z, 0.05f);
    EXPECT_EQ(out[i].colour, colours::kPath);
  }
  EXPECT_FLOAT_EQ(max_y - min_y, 0.4f);
  EXPECT_FLOAT_EQ(min_x, -0.2f);  // lengthened by half the width
  out.clear();
  AppendBand(std::vector<Eigen::Vector2d>{{1, 1}}, 0.4, 0.0, colours::kPath, &out);
  EXPECT_TRUE(out.empty());
}

TEST(Primitives, OutlineClosesThePolygon) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<ColourVertex> out;
  AppendOutline(square, 0.1, 0.0, colours::kPerceived, &out);
  EXPECT_EQ(out.size(), 24u);  // four sides
  out.clear();
  AppendFilledPolygon(square, 0.0, colours::kBlocking, &out);
  EXPECT_EQ(out.size(), 6u);  // a fan of two triangles
}

TEST(Primitives, SolidBoxHasTwelveTriangles) {
  std::vector<ColourVertex> out;
  AppendSolidBox({0, 0, 0}, {1, 2, 3}, colours::kEgo, &out);
  EXPECT_EQ(out.size(), 36u);
}

TEST(Primitives, BoxCornersAndVelocityExtension) {
  const core::Pose2 T_world_ego{10.0, 5.0, core::kPi / 2};
  core::OrientedBox box;
  box.centre = {2.0, 0.0};
  box.length_m = 4.0;
  box.width_m = 2.0;
  const auto corners = BoxCornersWorld(T_world_ego, box);
  // The rear-right corner (0, -1) in the ego frame: turned by 90 degrees, (11, 5) in the world.
  EXPECT_NEAR((corners[0] - Eigen::Vector2d(11.0, 5.0)).norm(), 0.0, 1e-12);
  core::Obstacle moving;
  moving.box = box;
  moving.velocity_mps = {5.0, 0.0};
  const auto extension = VelocityExtensionEgo(planning::MakeExtendedBound(moving, 2.0));
  EXPECT_NEAR((extension[0] - Eigen::Vector2d(4.0, 1.0)).norm(), 0.0, 1e-12);   // front-left
  EXPECT_NEAR((extension[1] - Eigen::Vector2d(14.0, 1.0)).norm(), 0.0, 1e-12);  // + 10 m
  EXPECT_NEAR((extension[2] - Eigen::Vector2d(14.0, -1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((extension[3] - Eigen::Vector2d(4.0, -1.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace jointsim::sim

// The renderer against a known scene (one box vehicle ahead of the ego, known cameras): the
// vehicle's pixels are where the projection says, the background and the ground where they
// should be, the perceived box's red outline on its edges, the path blue and the collision-free
// path cyan, a lidar point in its height colour; the same frame twice gives the same pixels.

#include "sim/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/render/render_scenes.h"

namespace jointsim::sim {
namespace {

using render_scenes::Centroid;
using render_scenes::KnownScene;
using render_scenes::MaybeSave;
using render_scenes::Near;

constexpr double kCentreTolPx = 2.0;

RenderConfig SmallConfig() {
  RenderConfig c;
  c.width_px = 320;
  c.height_px = 240;
  c.bev.metres_per_pixel = 0.1;  // 32 m x 24 m
  c.overlay = false;             // overlay_test.cpp tests the text and legend
  return c;
}

// The ground ends 10 m from the ego (the bird's-eye view's corners show the background), or
// far enough for its edge to stay above the vehicle in the chase view.
Renderer MakeRenderer(const KnownScene& scene, const RenderConfig& config,
                      double ground_half_size_m = 10.0) {
  return Renderer(render_scenes::GroundTown(scene.T_world_ego.translation(), ground_half_size_m),
                  {render_scenes::BoxMesh()}, config);
}

Eigen::Vector2d PixelOf(const Camera& camera, const Eigen::Vector3d& p_world) {
  const auto p = ProjectToPixel(camera, p_world);
  EXPECT_TRUE(p.has_value());
  return p ? p->pixel : Eigen::Vector2d::Zero();
}

Eigen::Vector3d OnGround(const core::Pose2& T_world_ego, double x_ego, double y_ego) {
  const Eigen::Vector2d p = T_world_ego * Eigen::Vector2d(x_ego, y_ego);
  return {p.x(), p.y(), 0.0};
}

TEST(Renderer, BevVehicleBackgroundGroundAndPerceivedBox) {
  KnownScene scene;
  const RenderConfig config = SmallConfig();
  Renderer renderer = MakeRenderer(scene, config);
  const Image& image = renderer.Draw(RenderView::kBev, scene.frame);
  render_scenes::MaybeSave(image, "known_scene_bev");
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  const Camera camera = renderer.CameraFor(RenderView::kBev, scene.T_world_ego);

  // The vehicle's roof: its mesh colour (lit from above), inside its green outline.
  int count = 0;
  const Eigen::Vector2d centroid = Centroid(
      image, [](Rgba c, int, int) { return Near(c, colours::kBevVehicle, 16); }, &count);
  const core::Pose2 T = scene.T_world_vehicle();
  const Eigen::Vector2d expected = PixelOf(camera, {T.x_m, T.y_m, render_scenes::kBoxHeightM});
  EXPECT_NEAR(expected.x(), 160.0 - 15.0, 1e-6);  // 1.5 m left of the ego: 15 px left
  EXPECT_NEAR(expected.y(), 120.0 - 80.0, 1e-6);  // 8 m ahead: 80 px up
  EXPECT_LT((centroid - expected).norm(), kCentreTolPx) << centroid.transpose();
  // 40 x 20 px, less the outline's inner pixel all round.
  EXPECT_GT(count, 600);
  EXPECT_LE(count, 800);

  // Off the ground plane (it ends 10 m from the ego): the background, exactly.
  EXPECT_EQ(image.At(image.width - 3, 2), colours::kBevBackground);
  // On it, behind the ego: the ground's colour, neither background nor an overlay.
  const Eigen::Vector2d ground = PixelOf(camera, OnGround(scene.T_world_ego, -6.0, 6.0));
  const Rgba g = image.At(static_cast<int>(ground.x()), static_cast<int>(ground.y()));
  EXPECT_TRUE(Near(g, MeshColour(SemanticClass::kGround, RenderView::kBev), 4));

  // The perceived box: red on the middle of each edge, not red at its centre.
  const auto& box = scene.perceived.front().box;
  const auto corners = box.Corners();
  for (size_t k = 0; k < 4; ++k) {
    const Eigen::Vector2d mid = 0.5 * (corners[k] + corners[(k + 1) % 4]);
    const Eigen::Vector2d px = PixelOf(camera, OnGround(scene.T_world_ego, mid.x(), mid.y()));
    const Rgba c = image.At(static_cast<int>(px.x()), static_cast<int>(px.y()));
    EXPECT_TRUE(Near(c, colours::kPerceived, 30)) << "edge " << k << " at " << px.transpose();
  }
  const Eigen::Vector2d centre =
      PixelOf(camera, OnGround(scene.T_world_ego, box.centre.x(), box.centre.y()));
  EXPECT_FALSE(Near(image.At(static_cast<int>(centre.x()), static_cast<int>(centre.y())),
                    colours::kPerceived, 60));
}

TEST(Renderer, BevGroundTruthOutlineLiesOnTheVehicleEdges) {
  KnownScene scene;
  Renderer renderer = MakeRenderer(scene, SmallConfig());
  const Image& image = renderer.Draw(RenderView::kBev, scene.frame);
  const Camera camera = renderer.CameraFor(RenderView::kBev, scene.T_world_ego);
  core::OrientedBox box{scene.T_ego_vehicle.translation(), scene.T_ego_vehicle.yaw_rad,
                        render_scenes::kBoxLengthM, render_scenes::kBoxWidthM};
  const auto corners = box.Corners();
  for (size_t k = 0; k < 4; ++k) {
    const Eigen::Vector2d mid = 0.5 * (corners[k] + corners[(k + 1) % 4]);
    const Eigen::Vector2d px = PixelOf(camera, OnGround(scene.T_world_ego, mid.x(), mid.y()));
    const Rgba c = image.At(static_cast<int>(px.x()), static_cast<int>(px.y()));
    EXPECT_TRUE(Near(c, colours::kGroundTruth, 60)) << "edge " << k;
  }
}

TEST(Renderer, BevPathBlueAndCollisionFreePathCyan) {
  KnownScene scene;
  const std::vector<Eigen::Vector2d> path = {{0.0, -2.0}, {10.0, -2.0}};
  const std::vector<Eigen::Vector2d> free = {{0.0, -2.0}, {5.0, -2.0}};
  scene.frame.path_ego = path;
  scene.frame.collision_free_path_ego = free;
  Renderer renderer = MakeRenderer(scene, SmallConfig());
  const Image& image = renderer.Draw(RenderView::kBev, scene.frame);
  const Camera camera = renderer.CameraFor(RenderView::kBev, scene.T_world_ego);
  const auto at = [&](double x, double y) {
    const Eigen::Vector2d px = PixelOf(camera, OnGround(scene.T_world_ego, x, y));
    return image.At(static_cast<int>(px.x()), static_cast<int>(px.y()));
  };
  EXPECT_TRUE(Near(at(2.5, -2.0), colours::kCollisionFreePath, 20));
  EXPECT_TRUE(Near(at(8.0, -2.0), colours::kPath, 20));
}

TEST(Renderer, LidarPointInItsHeightColour) {
  KnownScene scene;
  LidarPoint p;
  p.x_ego = -4.0f;
  p.y_ego = -6.0f;
  p.z_ego = 1.0f;
  p.semantic = SemanticClass::kBuilding;
  const std::vector<LidarPoint> cloud = {p};
  scene.frame.cloud = cloud;
  RenderConfig config = SmallConfig();
  config.point_size_px = 4.0;
  Renderer renderer = MakeRenderer(scene, config);
  const Camera camera = renderer.CameraFor(RenderView::kBev, scene.T_world_ego);
  const Eigen::Vector2d px = PixelOf(camera, OnGround(scene.T_world_ego, -4.0, -6.0));
  const Rgba by_height = renderer.Draw(RenderView::kBev, scene.frame)
                             .At(static_cast<int>(px.x()), static_cast<int>(px.y()));
  // The shader interpolates a 32-entry ramp of HeightColour.
  EXPECT_TRUE(Near(by_height, HeightColour(1.0), 12));

  config.points = PointColouring::kLabel;
  Renderer by_label = MakeRenderer(scene, config);
  const Rgba c = by_label.Draw(RenderView::kBev, scene.frame)
                     .At(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_TRUE(Near(c, LabelColour(SemanticClass::kBuilding), 2));
}

TEST(Renderer, ChaseVehicleSilhouetteMatchesItsProjectedCorners) {
  KnownScene scene;
  scene.frame.vehicles.erase(scene.frame.vehicles.begin());  // no ego: the vehicle alone
  Renderer renderer = MakeRenderer(scene, SmallConfig(), 200.0);
  const Image& image = renderer.Draw(RenderView::kChase, scene.frame);
  render_scenes::MaybeSave(image, "known_scene_chase");
  const Camera camera = renderer.CameraFor(RenderView::kChase, scene.T_world_ego);

  // The projected corners' bounding rectangle is the convex box's silhouette's.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  const core::Pose2 T = scene.T_world_vehicle();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector2d c = T * Eigen::Vector2d((k & 4 ? 0.5 : -0.5) * render_scenes::kBoxLengthM,
                                                  (k & 2 ? 0.5 : -0.5) * render_scenes::kBoxWidthM);
    const Eigen::Vector2d px =
        PixelOf(camera, {c.x(), c.y(), k & 1 ? render_scenes::kBoxHeightM : 0.0});
    lo = lo.cwiseMin(px);
    hi = hi.cwiseMax(px);
  }
  // Vehicle pixels: neither sky nor the (flat, evenly lit) ground, near the expected place.
  const Eigen::Vector2d ground_px = PixelOf(camera, OnGround(scene.T_world_ego, 3.0, -6.0));
  const Rgba ground = image.At(static_cast<int>(ground_px.x()), static_cast<int>(ground_px.y()));
  EXPECT_TRUE(Near(ground, MeshColour(SemanticClass::kGround, RenderView::kChase), 60));
  Eigen::Vector2d found_lo = Eigen::Vector2d::Constant(1e9);
  Eigen::Vector2d found_hi = Eigen::Vector2d::Constant(-1e9);
  int count = 0;
  const Eigen::Vector2d centroid = Centroid(
      image,
      [&](Rgba c, int x, int y) {
        const bool near = x > lo.x() - 10 && x < hi.x() + 10 && y > lo.y() - 10 && y < hi.y() + 10;
        if (!near || Near(c, colours::kSky, 20) || Near(c, ground, 20)) return false;
        found_lo = found_lo.cwiseMin(Eigen::Vector2d(x, y));
        found_hi = found_hi.cwiseMax(Eigen::Vector2d(x + 1, y + 1));
        return true;
      },
      &count);
  ASSERT_GT(count, 100);
  EXPECT_LT((found_lo - lo).cwiseAbs().maxCoeff(), kCentreTolPx)
      << found_lo.transpose() << " vs " << lo.transpose();
  EXPECT_LT((found_hi - hi).cwiseAbs().maxCoeff(), kCentreTolPx)
      << found_hi.transpose() << " vs " << hi.transpose();
  // The box's centre at half height projects near the middle of its pixels.
  const Eigen::Vector2d centre = PixelOf(camera, {T.x_m, T.y_m, 0.5 * render_scenes::kBoxHeightM});
  EXPECT_LT((centroid - centre).norm(), 0.15 * (hi - lo).norm());
}

TEST(Renderer, SameFrameSamePixels) {
  KnownScene scene;
  Renderer renderer = MakeRenderer(scene, SmallConfig());
  const Image first = renderer.Draw(RenderView::kChase, scene.frame);
  renderer.Draw(RenderView::kBev, scene.frame);
  const Image& again = renderer.Draw(RenderView::kChase, scene.frame);
  EXPECT_EQ(first.rgba, again.rgba);
}

TEST(Renderer, RejectsAnImageSizeOutOfRange) {
  KnownScene scene;
  RenderConfig config = SmallConfig();
  config.width_px = 8;
  EXPECT_THROW(MakeRenderer(scene, config), std::invalid_argument);
}

TEST(Renderer, RejectsAVehicleWithoutAMesh) {
  KnownScene scene;
  VehicleModel other = render_scenes::BoxModel();
  other.name = "other";
  scene.frame.vehicles[1].model = &other;
  Renderer renderer = MakeRenderer(scene, SmallConfig());
  EXPECT_THROW(renderer.Draw(RenderView::kBev, scene.frame), std::invalid_argument);
}

}  // namespace
}  // namespace jointsim::sim

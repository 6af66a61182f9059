// Cameras: the matrices against their textbook forms, and where world points land in the image
// of each view.

#include "sim/render/camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace jointsim::sim {
namespace {

constexpr double kPxTol = 1e-6;

Eigen::Vector2d Pixel(const Camera& camera, const Eigen::Vector3d& p_world) {
  const auto p = ProjectToPixel(camera, p_world);
  EXPECT_TRUE(p.has_value()) << p_world.transpose();
  return p ? p->pixel : Eigen::Vector2d::Constant(NAN);
}

TEST(Camera, PlanarTransformMatchesPose2) {
  const core::Pose2 T{3.0, -2.0, 0.8};
  const Eigen::Vector2d p(1.5, 4.0);
  const Eigen::Vector4d q = PlanarTransform(T) * Eigen::Vector4d(p.x(), p.y(), 2.0, 1.0);
  EXPECT_NEAR((q.head<2>() - T * p).norm(), 0.0, 1e-12);
  EXPECT_EQ(q.z(), 2.0);
}

TEST(Camera, LookAtPutsTheTargetOnTheMinusZAxis) {
  const Eigen::Vector3d eye(1, 2, 3), target(4, 6, 3);
  const Eigen::Matrix4d view = LookAt(eye, target, Eigen::Vector3d::UnitZ());
  const Eigen::Vector4d t = view * target.homogeneous();
  EXPECT_NEAR(t.x(), 0.0, 1e-12);
  EXPECT_NEAR(t.y(), 0.0, 1e-12);
  EXPECT_NEAR(t.z(), -5.0, 1e-12);  // 5 m in front
  const Eigen::Vector4d e = view * eye.homogeneous();
  EXPECT_NEAR(e.head<3>().norm(), 0.0, 1e-12);
}

TEST(Camera, PerspectiveMapsNearAndFarToTheDepthRange) {
  const Eigen::Matrix4d p = Perspective(M_PI / 2, 2.0, 1.0, 100.0);
  const auto ndc_z = [&](double depth) {
    const Eigen::Vector4d c = p * Eigen::Vector4d(0, 0, -depth, 1);
    return c.z() / c.w();
  };
  EXPECT_NEAR(ndc_z(1.0), -1.0, 1e-12);
  EXPECT_NEAR(ndc_z(100.0), 1.0, 1e-12);
  // 90 degrees vertically: a point at 45 degrees up is at the top edge; aspect 2 halves x.
  const Eigen::Vector4d c = p * Eigen::Vector4d(10, 10, -10, 1);
  EXPECT_NEAR(c.y() / c.w(), 1.0, 1e-12);
  EXPECT_NEAR(c.x() / c.w(), 0.5, 1e-12);
}

TEST(Camera, BevShowsTheHeadingUpAndTheLeftLeft) {
  const core::Pose2 T_world_ego{100.0, -40.0, 2.0};
  BevViewConfig config;
  config.metres_per_pixel = 0.1;
  const Camera camera = BevCamera(T_world_ego, config, 400, 300);
  const auto at = [&](double x_ego, double y_ego, double z = 0.0) {
    const Eigen::Vector2d p = T_world_ego * Eigen::Vector2d(x_ego, y_ego);
    return Pixel(camera, {p.x(), p.y(), z});
  };
  EXPECT_NEAR((at(0, 0) - Eigen::Vector2d(200, 150)).norm(), 0.0, kPxTol);
  EXPECT_NEAR((at(5, 0) - Eigen::Vector2d(200, 100)).norm(), 0.0, kPxTol);      // ahead: up
  EXPECT_NEAR((at(0, 3) - Eigen::Vector2d(170, 150)).norm(), 0.0, kPxTol);      // left: left
  EXPECT_NEAR((at(-15, -20) - Eigen::Vector2d(400, 300)).norm(), 0.0, kPxTol);  // the corner
  EXPECT_NEAR((at(2, 1, 30.0) - at(2, 1)).norm(), 0.0, kPxTol);  // orthographic: no parallax
  // Centred ahead of the ego: the ego moves down the image.
  config.centre_ahead_m = 4.0;
  const Camera ahead = BevCamera(T_world_ego, config, 400, 300);
  EXPECT_NEAR((Pixel(ahead, {100.0, -40.0, 0.0}) - Eigen::Vector2d(200, 190)).norm(), 0.0, kPxTol);
}

TEST(Camera, ChaseLooksAtItsTargetFromBehind) {
  const core::Pose2 T_world_ego{10.0, 20.0, -0.5};
  ChaseViewConfig config;
  const Camera camera = ChaseCamera(T_world_ego, config, 640, 360);
  const Eigen::Vector2d target = T_world_ego * Eigen::Vector2d(config.look_ahead_m, 0.0);
  EXPECT_NEAR(
      (Pixel(camera, {target.x(), target.y(), config.look_height_m}) - Eigen::Vector2d(320, 180))
          .norm(),
      0.0, kPxTol);
  // The ego is ahead of the eye and below the target; its left is left in the image.
  const Eigen::Vector2d ego = Pixel(camera, {10.0, 20.0, 0.0});
  EXPECT_NEAR(ego.x(), 320.0, kPxTol);
  EXPECT_GT(ego.y(), 180.0);
  const Eigen::Vector2d left = T_world_ego * Eigen::Vector2d(0.0, 2.0);
  EXPECT_LT(Pixel(camera, {left.x(), left.y(), 0.0}).x(), 320.0);
  // Behind the eye: no pixel.
  const Eigen::Vector2d behind = T_world_ego * Eigen::Vector2d(-30.0, 0.0);
  EXPECT_FALSE(ProjectToPixel(camera, {behind.x(), behind.y(), 1.0}).has_value());
  EXPECT_NEAR((camera.eye_world -
               Eigen::Vector3d(10.0 - 10.0 * std::cos(-0.5), 20.0 - 10.0 * std::sin(-0.5), 5.0))
                  .norm(),
              0.0, 1e-12);
}

TEST(Camera, SpheresOffTheImageAreNotVisible) {
  BevViewConfig bev;
  bev.metres_per_pixel = 0.1;
  const Camera top = BevCamera({}, bev, 400, 200);  // 40 m across, 20 m ahead-to-back
  EXPECT_TRUE(SphereMayBeVisible(top, {0, 0, 0}, 1.0));
  EXPECT_TRUE(SphereMayBeVisible(top, {11.0, 0, 0}, 2.0));   // pokes in past the top edge
  EXPECT_FALSE(SphereMayBeVisible(top, {13.0, 0, 0}, 2.0));  // 1 m beyond it
  EXPECT_TRUE(SphereMayBeVisible(top, {0, 21.0, 0}, 2.0));
  EXPECT_FALSE(SphereMayBeVisible(top, {0, 23.0, 0}, 2.0));  // beyond the left edge
  const Camera chase = ChaseCamera({}, ChaseViewConfig{}, 320, 240);
  EXPECT_TRUE(SphereMayBeVisible(chase, {20, 0, 1}, 3.0));
  EXPECT_FALSE(SphereMayBeVisible(chase, {-30, 0, 1}, 3.0));   // behind the eye
  EXPECT_FALSE(SphereMayBeVisible(chase, {20, 60, 1}, 3.0));   // far to the left
  EXPECT_FALSE(SphereMayBeVisible(chase, {1000, 0, 1}, 3.0));  // past the far plane
}

TEST(Camera, DepthGrowsAwayFromTheEye) {
  const Camera camera = ChaseCamera({}, ChaseViewConfig{}, 320, 240);
  const auto near = ProjectToPixel(camera, {5.0, 0.0, 0.0});
  const auto far = ProjectToPixel(camera, {50.0, 0.0, 0.0});
  ASSERT_TRUE(near && far);
  EXPECT_LT(near->depth, far->depth);
  EXPECT_GT(near->depth, 0.0);
  EXPECT_LT(far->depth, 1.0);
}

}  // namespace
}  // namespace jointsim::sim

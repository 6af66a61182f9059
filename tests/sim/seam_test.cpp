// What the tracker does about moving vehicles staying skewed: a sedan following the ego at
// 15 m/s, 10 m behind, straddles the revolution's seam (scan_start_azimuth_deg 180): its left
// half is fired at the revolution's start, its right half at the end. After ego de-skew the
// halves are one tick of the sedan's travel apart (0.75 m along it); object-level de-skew moves
// the points of its confirmed track by the track's motion, and the halves meet again.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/sensing/sensing.h"
#include "sim/town/town.h"

namespace jointsim::sim {
namespace {

constexpr double kDt = 0.05, kSpeed = 15.0, kGap = 10.0, kLaneY = -1.75;

// Per tick: how far the left half of the follower's front face is behind its right half, from
// the non-ground points perception clusters (the face below the bonnet: 0.4 to 0.9 m up).
std::vector<double> HalvesApart(bool deskew_tracks) {
  Scenario sc;
  sc.name = "seam_test";
  sc.seed = 5;
  sc.town.preset = "straight";
  sc.perception.source = PerceptionSource::kLidar;
  sc.lidar.range_stddev_m = 0.0;
  sc.perception.pipeline.deskew_tracks.enabled = deskew_tracks;
  Town town = BuildTown(sc.town);  // open ground: only ground, road and sidewalk
  std::erase_if(town.meshes, [](const TriangleMesh& m) {
    return m.semantic != SemanticClass::kGround && m.semantic != SemanticClass::kRoad &&
           m.semantic != SemanticClass::kSidewalk;
  });
  LidarSensing sensing(sc, town, 2);
  const VehicleModel* sedan = FindVehicleModel("sedan");
  const std::vector<Actor> actors = {{0, ActorRole::kEgo, sedan}, {1, ActorRole::kNpc, sedan}};
  auto at = [](int tick) {
    const double x = 60.0 + kSpeed * kDt * tick;
    return std::vector<VehicleState>{{{x, kLaneY, 0.0}, {kSpeed, 0.0}, kSpeed},
                                     {{x - kGap, kLaneY, 0.0}, {kSpeed, 0.0}, kSpeed}};
  };
  const double face_x = -kGap + 0.5 * sedan->length_m;
  std::vector<double> apart;
  for (int tick = 1; tick <= 20; ++tick) {
    const std::vector<VehicleState> before = at(tick - 1), now = at(tick);
    sensing.UpdateScene(before, now, actors);
    sensing.Scan(before[0].T_world_vehicle, now[0].T_world_vehicle, tick);
    const auto perceived = sensing.Perceive(kSpeed, 0.0, kDt, now[0].T_world_vehicle);
    double sum[2] = {0.0, 0.0};
    int n[2] = {0, 0};
    for (const Eigen::Vector3f& p : perceived.frame.non_ground_points) {
      if (std::abs(p.x() - face_x) > 2.0 || p.z() < 0.4f || p.z() > 0.9f) continue;
      if (std::abs(p.y()) < 0.2f || std::abs(p.y()) > 0.7f) continue;
      const int left = p.y() > 0.0f ? 1 : 0;
      sum[left] += p.x();
      ++n[left];
    }
    apart.push_back(n[0] > 0 && n[1] > 0 ? sum[0] / n[0] - sum[1] / n[1] : INFINITY);
  }
  return apart;
}

TEST(Seam, AFollowerAcrossTheSeamIsJoinedByItsTracksMotion) {
  const std::vector<double> split = HalvesApart(false), joined = HalvesApart(true);
  // Ticks 10-19: the track is confirmed and its speed has settled. Without object de-skew the
  // halves are most of a tick's travel apart: the face's points at |y| 0.2-0.7 m, 8 m behind,
  // are fired 0.98 of a revolution apart (0.74 m; 0.655 m measured on the voxel means).
  for (size_t k = 10; k < split.size(); ++k) {
    std::printf(
        "tick %2zu: left half of the front face behind the right by %.3f m without "
        "object de-skew, %.3f m with it\n",
        k + 1, split[k], joined[k]);
    EXPECT_NEAR(split[k], 0.98 * kSpeed * kDt, 0.1);
    EXPECT_NEAR(joined[k], 0.0, 0.05);
  }
}

}  // namespace
}  // namespace jointsim::sim

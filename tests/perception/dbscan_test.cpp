// DBSCAN (perception/dbscan.h): vehicles separated and kept whole in a lidar scan, and the same
// clustering as a brute-force O(n^2) DBSCAN on random clouds.

#include "perception/dbscan.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "core/random.h"
#include "perception/ground.h"
#include "synthetic_scene.h"

namespace jointsim::perception {
namespace {

// Non-ground points of a scan (the true ground is z = 0), voxel filtered as in the pipeline.
Points3f ScanObjects(const test::Scene& scene) {
  const core::PointCloud cloud = test::ScanScene(scene, core::Pose2{}, 0.0, test::LidarSpec{}, 0);
  Points3f roi, voxels, above;
  CropRegionOfInterest(cloud, RoiConfig{}, roi);
  VoxelWorkspace ws;
  VoxelDownsample(roi, VoxelConfig{}, ws, voxels);
  RemoveGround(voxels, GroundPlane{}, GroundConfig{}, above);
  return above;
}

// Which cluster labels the points inside each box carry (BEV test with a 0.1 m margin), for
// the points below max_z_m.
std::map<int, std::set<int>> LabelsPerBox(const Points3f& points, const Clusters& clusters,
                                          const std::vector<core::OrientedBox>& boxes,
                                          float max_z_m = 100.0f) {
  std::map<int, std::set<int>> out;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].z() > max_z_m) continue;
    for (size_t b = 0; b < boxes.size(); ++b) {
      const Eigen::Vector2d d = points[i].head<2>().cast<double>() - boxes[b].centre;
      if (std::abs(d.dot(boxes[b].axis())) <= 0.5 * boxes[b].length_m + 0.1 &&
          std::abs(d.dot(boxes[b].normal())) <= 0.5 * boxes[b].width_m + 0.1) {
        out[static_cast<int>(b)].insert(clusters.labels[i]);
      }
    }
  }
  return out;
}

struct Pieces {
  int grounded = 0;       ///< clusters reaching below 1 m: the body (roof lines float)
  int body_clusters = 0;  ///< distinct labels on the car's points below 1.2 m
  int noise = 0;          ///< body points left as noise
};

Pieces CountPieces(const Points3f& points, const Clusters& clusters, const core::OrientedBox& box) {
  Pieces out;
  std::set<int> body, grounded;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d d = points[i].head<2>().cast<double>() - box.centre;
    if (std::abs(d.dot(box.axis())) > 0.5 * box.length_m + 0.1 ||
        std::abs(d.dot(box.normal())) > 0.5 * box.width_m + 0.1) {
      continue;
    }
    const int label = clusters.labels[i];
    if (label == kNoise && points[i].z() < 1.2f) ++out.noise;
    if (label != kNoise && points[i].z() < 1.0f) grounded.insert(label);
    if (points[i].z() < 1.2f) body.insert(label);
  }
  out.grounded = static_cast<int>(grounded.size());
  out.body_clusters = static_cast<int>(body.size());
  return out;
}

TEST(Dbscan, SeparatesTwoCarsOnePointFiveMetresApart) {
  // Side by side ahead of the ego, 1.5 m between their sides: no cluster holds both.
  for (const double range : {8.0, 14.0, 20.0}) {
    for (const double yaw : {0.0, 0.4, 1.2}) {
      test::Scene scene;
      const Eigen::Vector2d across(-std::sin(yaw), std::cos(yaw));
      const Eigen::Vector2d middle(range, 0.0);
      scene.objects = {test::MakeVehicle(0, middle + 1.7 * across, yaw),  // 1.9 m wide cars
                       test::MakeVehicle(1, middle - 1.7 * across, yaw)};
      const Points3f points = ScanObjects(scene);
      Clusters clusters;
      DbscanWorkspace ws;
      Dbscan(points, DbscanConfig{}, ws, clusters);
      const auto labels =
          LabelsPerBox(points, clusters, {scene.objects[0].footprint, scene.objects[1].footprint});
      ASSERT_EQ(labels.size(), 2u);
      for (const int label : labels.at(0)) {
        EXPECT_EQ(labels.at(1).count(label), 0u) << "merged, range " << range << " yaw " << yaw;
      }
    }
  }
  // Parked in a row along the curb, 1.5 m between bumpers, passed at 4-8 m: each car's body
  // (below 1.2 m) in one cluster of its own.
  for (const double lateral : {4.0, 6.0, 8.0}) {
    for (const double ahead : {-6.0, 0.0, 3.0, 10.0}) {
      test::Scene scene;
      scene.objects = {test::MakeVehicle(0, {ahead - 3.05, lateral}, 0.0),  // 4.6 m long
                       test::MakeVehicle(1, {ahead + 3.05, lateral}, 0.0)};
      const Points3f points = ScanObjects(scene);
      Clusters clusters;
      DbscanWorkspace ws;
      Dbscan(points, DbscanConfig{}, ws, clusters);
      const auto labels = LabelsPerBox(
          points, clusters, {scene.objects[0].footprint, scene.objects[1].footprint}, 1.2f);
      ASSERT_EQ(labels.size(), 2u);
      EXPECT_EQ(labels.at(0).size(), 1u) << "lateral " << lateral << " ahead " << ahead;
      EXPECT_EQ(labels.at(1).size(), 1u) << "lateral " << lateral << " ahead " << ahead;
      EXPECT_NE(*labels.at(0).begin(), *labels.at(1).begin());
      EXPECT_EQ(labels.at(0).count(kNoise) + labels.at(1).count(kNoise), 0u);
    }
  }
}

TEST(Dbscan, KeepsOneCarWhole) {
  // Within 20 m, at any bearing, for headings that are not within 15 deg of grazing a face, a
  // car's body is one cluster without noise. (A face seen at grazing incidence is sampled in
  // strips one column apart, metres apart at range, which no eps below 1.5 m can join.) From a
  // 1.9 m roof mount, a flat roof is scanned by lines more than eps apart beyond ~9 m: those
  // come out as separate clusters floating above 1 m, which the classifier drops.
  int fully_whole = 0, cases = 0;
  for (const double range : {6.0, 10.0, 15.0, 20.0}) {
    for (const double bearing : {0.0, 1.0, 2.5, -1.5}) {
      for (const double view_deg : {30.0, 45.0, 60.0, 120.0, 135.0, 150.0, 210.0, 240.0, 315.0}) {
        const double yaw = bearing - view_deg * core::kPi / 180.0;
        test::Scene scene;
        scene.objects = {
            test::MakeVehicle(0, {range * std::cos(bearing), range * std::sin(bearing)}, yaw)};
        const Points3f points = ScanObjects(scene);
        Clusters clusters;
        DbscanWorkspace ws;
        Dbscan(points, DbscanConfig{}, ws, clusters);
        const Pieces pieces = CountPieces(points, clusters, scene.objects[0].footprint);
        const std::string where = "range " + std::to_string(range) + " bearing " +
                                  std::to_string(bearing) + " view " + std::to_string(view_deg);
        EXPECT_EQ(pieces.grounded, 1) << where;
        EXPECT_EQ(pieces.body_clusters, 1) << where;
        EXPECT_EQ(pieces.noise, 0) << where;
        ++cases;
        fully_whole += clusters.size() == 1 ? 1 : 0;
      }
    }
  }
  std::printf("one cluster for the whole car (roof included) in %d of %d views\n", fully_whole,
              cases);
}

TEST(Dbscan, KeepsADistantCarWhole) {
  test::Scene scene;
  scene.objects = {test::MakeVehicle(0, {38.0, 6.0}, 0.7)};
  const Points3f points = ScanObjects(scene);
  DbscanWorkspace ws;
  Clusters clusters;
  Dbscan(points, DbscanConfig{}, ws, clusters);
  ASSERT_EQ(clusters.size(), 1);
  EXPECT_EQ(clusters.ClusterSize(0), static_cast<int>(points.size()));
}

// Textbook O(n^2) DBSCAN.
std::vector<int> BruteForce(const Points3f& points, double eps, int min_points,
                            std::vector<char>& core) {
  const size_t n = points.size();
  std::vector<std::vector<int>> nb(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      if ((points[i] - points[j]).squaredNorm() <= static_cast<float>(eps * eps)) {
        nb[i].push_back(static_cast<int>(j));
      }
    }
  }
  core.assign(n, 0);
  for (size_t i = 0; i < n; ++i) core[i] = nb[i].size() >= static_cast<size_t>(min_points);
  std::vector<int> label(n, -1);
  int c = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!core[i] || label[i] >= 0) continue;
    std::vector<int> stack = {static_cast<int>(i)};
    label[i] = c;
    while (!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      if (!core[static_cast<size_t>(q)]) continue;
      for (const int j : nb[static_cast<size_t>(q)]) {
        if (label[static_cast<size_t>(j)] < 0) {
          label[static_cast<size_t>(j)] = c;
          stack.push_back(j);
        }
      }
    }
    ++c;
  }
  return label;
}

TEST(Dbscan, MatchesBruteForceOnRandomClouds) {
  for (uint64_t trial = 0; trial < 12; ++trial) {
    const core::CounterRng rng(trial, core::RandomPurpose::kPerception, 77);
    uint64_t k = 0;
    Points3f points;
    // Blobs and uniform clutter in a 30 m x 30 m x 3 m box.
    for (int blob = 0; blob < 15; ++blob) {
      const float cx = static_cast<float>(rng.Uniform(k++, -15, 15));
      const float cy = static_cast<float>(rng.Uniform(k++, -15, 15));
      const Eigen::Vector3f centre(cx, cy, static_cast<float>(rng.Uniform(k++, 0, 3)));
      const int n = 20 + static_cast<int>(rng.Below(k++, 80));
      for (int i = 0; i < n; ++i) {
        const float dx = static_cast<float>(rng.Normal(k++) * 0.5);
        const float dy = static_cast<float>(rng.Normal(k++) * 0.5);
        points.push_back(centre +
                         Eigen::Vector3f(dx, dy, static_cast<float>(rng.Normal(k++) * 0.3)));
      }
    }
    for (int i = 0; i < 400; ++i) {
      const float x = static_cast<float>(rng.Uniform(k++, -15, 15));
      const float y = static_cast<float>(rng.Uniform(k++, -15, 15));
      points.emplace_back(x, y, static_cast<float>(rng.Uniform(k++, 0, 3)));
    }
    DbscanConfig config;
    config.use_z = true;
    DbscanWorkspace ws;
    Clusters clusters;
    Dbscan(points, config, ws, clusters);
    std::vector<char> core;
    const std::vector<int> ref = BruteForce(points, config.eps_m, config.min_points, core);

    // Same noise; core points partitioned identically (up to renaming); each border point in
    // a cluster that holds one of its core neighbours (DBSCAN's only freedom).
    std::map<int, int> to_ref, from_ref;
    for (size_t i = 0; i < points.size(); ++i) {
      const int got = clusters.labels[i];
      ASSERT_EQ(got == kNoise, ref[i] < 0) << "trial " << trial << " point " << i;
      if (!core[i]) continue;
      const auto [it, fresh] = to_ref.emplace(got, ref[i]);
      ASSERT_EQ(it->second, ref[i]) << "trial " << trial;
      const auto [it2, fresh2] = from_ref.emplace(ref[i], got);
      ASSERT_EQ(it2->second, got) << "trial " << trial;
    }
    for (size_t i = 0; i < points.size(); ++i) {
      if (core[i] || ref[i] < 0) continue;
      bool ok = false;
      for (size_t j = 0; j < points.size(); ++j) {
        ok = ok || (core[j] && clusters.labels[j] == clusters.labels[i] &&
                    (points[i] - points[j]).squaredNorm() <=
                        static_cast<float>(config.eps_m * config.eps_m));
      }
      EXPECT_TRUE(ok) << "border point " << i << " of trial " << trial;
    }
    // Indices grouped by cluster, ascending within each.
    for (int c = 0; c < clusters.size(); ++c) {
      for (int q = clusters.offsets[static_cast<size_t>(c)];
           q < clusters.offsets[static_cast<size_t>(c) + 1]; ++q) {
        EXPECT_EQ(clusters.labels[static_cast<size_t>(clusters.indices[static_cast<size_t>(q)])],
                  c);
      }
    }
  }
}

}  // namespace
}  // namespace jointsim::perception

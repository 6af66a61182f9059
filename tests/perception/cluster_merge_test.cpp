// Stacked clusters joined (perception/cluster_merge.h): a far car's body and roof, split at its
// windows, become one cluster; side-by-side objects, far-apart ones and a hedge beside a canopy
// stay apart; the joined clusters keep DBSCAN's numbering and order.

#include "perception/cluster_merge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "perception/classifier.h"
#include "perception/lshape.h"

namespace jointsim::perception {
namespace {

// Points on a vertical strip from (x0, y0) to (x1, y1), z from z0 to z1, spaced like the
// HDL-64E's returns at 30 m (0.1 m across, 0.2 m up).
void Strip(Points3f& out, double x0, double y0, double x1, double y1, double z0, double z1) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::lround(length / 0.1)));
  for (double z = z0; z <= z1 + 1e-9; z += 0.2) {
    for (int k = 0; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      out.emplace_back(static_cast<float>(x0 + s * (x1 - x0)),
                       static_cast<float>(y0 + s * (y1 - y0)), static_cast<float>(z));
    }
  }
}

// A horizontal patch (a roof) over [x0, x1] x [y0, y1] at height z, spacing 0.15 m.
void Patch(Points3f& out, double x0, double x1, double y0, double y1, double z) {
  for (double x = x0; x <= x1 + 1e-9; x += 0.15)
    for (double y = y0; y <= y1 + 1e-9; y += 0.15)
      out.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

Clusters Cluster(const Points3f& points) {
  DbscanWorkspace ws;
  Clusters clusters;
  Dbscan(points, DbscanConfig{}, ws, clusters);
  return clusters;
}

// A car 30 m ahead seen from behind: its boot's face (z 0.4-0.6) and, 1.5 m further and a
// window's height above, its roof (z 1.2-1.4).
void FarCarFromBehind(Points3f& out) {
  Strip(out, 30.0, -0.9, 30.0, 0.9, 0.4, 0.6);
  Patch(out, 31.5, 32.5, -0.7, 0.7, 1.2);
  Patch(out, 31.5, 32.5, -0.7, 0.7, 1.4);
}

// The invariants Dbscan states: labels, offsets and indices agree, and indices ascend within
// each cluster.
void ExpectConsistent(const Clusters& clusters) {
  ASSERT_EQ(clusters.offsets.back(), static_cast<int32_t>(clusters.indices.size()));
  for (int c = 0; c < clusters.size(); ++c) {
    const auto begin = clusters.indices.begin() + clusters.offsets[static_cast<size_t>(c)];
    const auto end = clusters.indices.begin() + clusters.offsets[static_cast<size_t>(c) + 1];
    EXPECT_TRUE(std::is_sorted(begin, end)) << c;
    for (auto it = begin; it != end; ++it) EXPECT_EQ(clusters.labels[static_cast<size_t>(*it)], c);
  }
  const auto clustered = std::count_if(clusters.labels.begin(), clusters.labels.end(),
                                       [](int32_t label) { return label != kNoise; });
  EXPECT_EQ(static_cast<size_t>(clustered), clusters.indices.size());
}

BoxFit FitCluster(const Points3f& points, const Clusters& clusters, int c) {
  LShapeWorkspace ws;
  return FitLShape(points, clusters.indices.data() + clusters.offsets[static_cast<size_t>(c)],
                   clusters.ClusterSize(c), LShapeConfig{}, ws);
}

TEST(ClusterMerge, JoinsAFarCarsBodyAndRoofIntoAVehicle) {
  Points3f points;
  FarCarFromBehind(points);
  Clusters clusters = Cluster(points);
  ASSERT_EQ(clusters.size(), 2) << "DBSCAN keeps the window gap (the case this stage is for)";
  const ClassifierConfig classifier;
  // Apart, neither is a vehicle: the body is too low, the roof floats.
  EXPECT_EQ(Classify(FitCluster(points, clusters, 0), classifier), ClassReason::kTooLow);
  EXPECT_EQ(Classify(FitCluster(points, clusters, 1), classifier), ClassReason::kFloating);
  ClusterMergeWorkspace ws;
  EXPECT_EQ(MergeStackedClusters(points, ClusterMergeConfig{}, ws, clusters), 1);
  ASSERT_EQ(clusters.size(), 1);
  EXPECT_EQ(clusters.ClusterSize(0), static_cast<int>(points.size()));
  ExpectConsistent(clusters);
  EXPECT_EQ(Classify(FitCluster(points, clusters, 0), classifier), ClassReason::kVehicle);
  // Disabled, nothing changes.
  Clusters apart = Cluster(points);
  ClusterMergeConfig off;
  off.enabled = false;
  EXPECT_EQ(MergeStackedClusters(points, off, ws, apart), 0);
  EXPECT_EQ(apart.size(), 2);
  // Nor nearer than min_range_m (there every object is dense enough to be whole).
  ClusterMergeConfig near;
  near.min_range_m = 31.0;  // the body is 30 m away, the roof 32 m
  EXPECT_EQ(MergeStackedClusters(points, near, ws, apart), 0);
  EXPECT_EQ(apart.size(), 2);
}

TEST(ClusterMerge, KeepsSideBySideFarApartAndOversizedClustersApart) {
  ClusterMergeWorkspace ws;
  {  // Two parked cars 1.5 m apart: their heights overlap, they are not stacked.
    Points3f points;
    Strip(points, 30.0, 3.0, 34.5, 3.0, 0.3, 1.5);
    Strip(points, 36.0, 3.0, 40.5, 3.0, 0.3, 1.5);
    Clusters clusters = Cluster(points);
    ASSERT_EQ(clusters.size(), 2);
    EXPECT_EQ(MergeStackedClusters(points, ClusterMergeConfig{}, ws, clusters), 0);
    EXPECT_EQ(clusters.size(), 2);
  }
  {  // A whole car (up to 1.5 m) and a fence top or a canopy's underside just above it: the
     // lower cluster is a vehicle of its own.
    Points3f points;
    Strip(points, 30.0, -3.0, 34.5, -3.0, 0.3, 1.5);
    Patch(points, 31.0, 33.0, -3.9, -3.7, 2.0);
    Clusters clusters = Cluster(points);
    ASSERT_EQ(clusters.size(), 2);
    EXPECT_EQ(MergeStackedClusters(points, ClusterMergeConfig{}, ws, clusters), 0);
  }
  {  // A low wall and a roof 2.5 m beyond it: stacked, but further apart than max_gap_xy_m.
    Points3f points;
    Strip(points, 30.0, -2.0, 30.0, 2.0, 0.3, 0.7);
    Patch(points, 32.5, 33.5, -0.7, 0.7, 1.3);
    Clusters clusters = Cluster(points);
    ASSERT_EQ(clusters.size(), 2);
    EXPECT_EQ(MergeStackedClusters(points, ClusterMergeConfig{}, ws, clusters), 0);
  }
  {  // A 9 m hedge and, 0.7 m beside it and 0.6 m above, a canopy's underside: stacked and
     // near, but together no vehicle's size.
    Points3f points;
    Strip(points, 30.0, 6.0, 39.0, 6.0, 0.2, 1.0);
    Patch(points, 32.0, 36.0, 6.7, 9.0, 1.6);
    Clusters clusters = Cluster(points);
    ASSERT_EQ(clusters.size(), 2);
    EXPECT_EQ(MergeStackedClusters(points, ClusterMergeConfig{}, ws, clusters), 0);
    ClusterMergeConfig large;
    large.max_extent_m = 12.0;
    EXPECT_EQ(MergeStackedClusters(points, large, ws, clusters), 1);  // the size is what parts them
  }
}

TEST(ClusterMerge, JoinedClustersKeepTheirFirstMembersPlace) {
  // Clusters in DBSCAN's order: a wall (0), a far car's body (1), a post (2), the car's roof
  // (3: its points come last). Joined: the wall 0, the car 1 (body and roof), the post 2.
  Points3f points;
  Strip(points, 5.0, 8.0, 8.0, 8.0, 0.2, 1.8);
  Strip(points, 30.0, -0.9, 30.0, 0.9, 0.4, 0.6);
  const size_t post_begin = points.size();
  Strip(points, 12.0, -8.0, 13.0, -8.0, 0.2, 1.4);
  const size_t roof_begin = points.size();
  Patch(points, 31.5, 32.5, -0.7, 0.7, 1.2);
  Patch(points, 31.5, 32.5, -0.7, 0.7, 1.4);
  Clusters clusters = Cluster(points);
  ASSERT_EQ(clusters.size(), 4);
  ASSERT_EQ(clusters.labels[roof_begin], 3);
  ClusterMergeWorkspace ws;
  EXPECT_EQ(MergeStackedClusters(points, ClusterMergeConfig{}, ws, clusters), 1);
  ASSERT_EQ(clusters.size(), 3);
  ExpectConsistent(clusters);
  EXPECT_EQ(clusters.labels[0], 0);
  EXPECT_EQ(clusters.labels[roof_begin], 1);
  EXPECT_EQ(clusters.labels.back(), 1);
  EXPECT_EQ(clusters.labels[post_begin], 2);
  // The same points give the same clusters again (the workspace's buffers are reused).
  Clusters again = Cluster(points);
  MergeStackedClusters(points, ClusterMergeConfig{}, ws, again);
  EXPECT_EQ(again.labels, clusters.labels);
  EXPECT_EQ(again.indices, clusters.indices);
  EXPECT_EQ(again.offsets, clusters.offsets);
}

}  // namespace
}  // namespace jointsim::perception

// Region of interest and voxel down-sampling (perception/preprocess.h).

#include "perception/preprocess.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <span>
#include <tuple>

namespace jointsim::perception {
namespace {

core::CloudPoint P(float x, float y, float z) { return {x, y, z, 0.5f}; }

TEST(Roi, KeepsTheRectangleAndCutsTheEgoBody) {
  const core::PointCloud cloud = {P(10, 0, 0.5f),
                                  P(50, 0, 0.5f),
                                  P(-31, 0, 0.5f),
                                  P(0, 31, 0.5f),
                                  P(1.0f, 0.5f, 1),
                                  P(10, 0, 3.5f),
                                  P(std::numeric_limits<float>::quiet_NaN(), 0, 0),
                                  P(-29, -29, 0)};
  Points3f out;
  RoiConfig rectangle;
  rectangle.circular = false;  // the default is the 60 m disc (issue 16's far range)
  CropRegionOfInterest(cloud, rectangle, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], Eigen::Vector3f(10, 0, 0.5f));
  EXPECT_EQ(out[1], Eigen::Vector3f(-29, -29, 0));
}

TEST(Roi, Circular) {
  RoiConfig config;
  config.circular = true;
  config.radius_m = 20.0;
  const core::PointCloud cloud = {P(14, 14, 0), P(15, 14, 0), P(0, -19.9f, 0)};
  Points3f out;
  CropRegionOfInterest(cloud, config, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].y(), -19.9f);
}

TEST(Voxel, AveragesEachVoxelInFirstArrivalOrder) {
  VoxelConfig config;
  config.voxel_size_m = 1.0;
  const Points3f in = {{0.1f, 0.1f, 0.1f},
                       {5.5f, 0.5f, 0.5f},
                       {0.9f, 0.9f, 0.9f},
                       {-0.5f, 0.5f, 0.5f},
                       {5.7f, 0.7f, 0.1f}};
  VoxelWorkspace ws;
  Points3f out;
  VoxelDownsample(in, config, ws, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out[0].x(), 0.5f, 1e-6f);
  EXPECT_NEAR(out[1].x(), 5.6f, 1e-6f);
  EXPECT_NEAR(out[1].z(), 0.3f, 1e-6f);
  EXPECT_NEAR(out[2].x(), -0.5f, 1e-6f);  // negative coordinates get their own voxel
}

TEST(Voxel, DenseCloudKeepsOnePointPerOccupiedVoxel) {
  // A 3 m x 3 m x 0.1 m slab sampled every 1 cm, voxels of 0.15 m: 20 x 20 voxels (one layer).
  Points3f in;
  for (int i = 0; i < 300; ++i) {
    for (int j = 0; j < 300; ++j) in.emplace_back(0.005f + 0.01f * i, 0.005f + 0.01f * j, 0.05f);
  }
  VoxelWorkspace ws;
  Points3f out;
  VoxelDownsample(in, VoxelConfig{}, ws, out);
  EXPECT_EQ(out.size(), 400u);
  // Reuse: the same result from warmed-up buffers.
  Points3f again;
  VoxelDownsample(in, VoxelConfig{}, ws, again);
  EXPECT_EQ(out, again);
}

// The filter against the plain definition (a map of voxels, sums in input
// order, emitted in first-arrival order) on 60,000 clustered points, run in an arena of 3
// threads as the pipeline runs it: identical coordinates; and in pieces, identical bits.
TEST(Voxel, EqualsThePlainDefinition) {
  std::mt19937 rng(7);
  std::normal_distribution<float> around(0.0f, 0.4f);
  std::uniform_real_distribution<float> centre(-40.0f, 40.0f);
  Points3f in;
  for (int blob = 0; blob < 300; ++blob) {
    const Eigen::Vector3f c(centre(rng), centre(rng), 0.5f * centre(rng) / 40.0f);
    for (int k = 0; k < 200; ++k)
      in.emplace_back(c + Eigen::Vector3f(around(rng), around(rng), around(rng)));
  }
  const VoxelConfig config;
  using Key = std::tuple<int64_t, int64_t, int64_t>;
  std::map<Key, std::pair<Eigen::Vector3d, int>> voxels;
  std::vector<Key> order;
  for (const Eigen::Vector3f& p : in) {
    const Key key{static_cast<int64_t>(std::floor(p.x() * (1.0 / config.voxel_size_m))),
                  static_cast<int64_t>(std::floor(p.y() * (1.0 / config.voxel_size_m))),
                  static_cast<int64_t>(std::floor(p.z() * (1.0 / config.voxel_size_m)))};
    auto [it, inserted] = voxels.try_emplace(key, Eigen::Vector3d::Zero(), 0);
    if (inserted) order.push_back(key);
    it->second.first += p.cast<double>();
    ++it->second.second;
  }
  // Any thread count (the keys and means run over fixed chunks), and a second call reusing the
  // emptied table.
  for (const int threads : {1, 2, 3}) {
    Points3f out;
    VoxelWorkspace ws;
    tbb::task_arena arena(threads);
    for (int call = 0; call < 2; ++call) {
      arena.execute([&] { VoxelDownsample(in, config, ws, out); });
      ASSERT_EQ(out.size(), order.size()) << threads << " threads";
      ASSERT_GT(out.size(), 20000u);
      for (size_t i = 0; i < order.size(); ++i) {
        const auto& [sum, count] = voxels.at(order[i]);
        ASSERT_EQ(out[i], (sum / count).cast<float>()) << "voxel " << i << ", " << threads;
      }
    }
  }
  // Fed in uneven pieces (as the pipeline's fused pass feeds it), with room for more points
  // than come: the same bits.
  Points3f whole, pieces;
  VoxelWorkspace ws;
  VoxelDownsample(in, config, ws, whole);
  VoxelBegin(3 * in.size(), ws);
  for (size_t begin = 0, size = 1; begin < in.size(); begin += size, size = size * 7 + 3) {
    const std::span<const Eigen::Vector3f> piece =
        std::span(in).subspan(begin, std::min(size, in.size() - begin));
    std::vector<uint64_t> keys(piece.size());
    std::vector<uint32_t> homes(piece.size());
    VoxelKeys(piece, config, ws, keys.data(), homes.data());
    VoxelAdd(piece, keys.data(), homes.data(), ws);
  }
  VoxelFinish(ws, pieces);
  ASSERT_EQ(pieces.size(), whole.size());
  EXPECT_EQ(std::memcmp(pieces.data(), whole.data(), whole.size() * sizeof(Eigen::Vector3f)), 0);
}

}  // namespace
}  // namespace jointsim::perception

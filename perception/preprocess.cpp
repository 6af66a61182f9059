#include "perception/preprocess.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "perception/parallel.h"

namespace jointsim::perception {

namespace {

constexpr size_t kChunk = 8192;  ///< points per parallel chunk (fixed: never the thread count)

}  // namespace

void CropRegionOfInterest(const core::PointCloud& cloud_ego, const RoiConfig& config,
                          Points3f& out_ego, std::vector<Points3f>& parts) {
  const float r2 = static_cast<float>(config.radius_m * config.radius_m);
  const float x_min = static_cast<float>(config.x_min_m);
  const float x_max = static_cast<float>(config.x_max_m);
  const float y_half = static_cast<float>(config.y_half_width_m);
  const float z_min = static_cast<float>(config.z_min_m);
  const float z_max = static_cast<float>(config.z_max_m);
  const float ego_l = static_cast<float>(config.ego_half_length_m);
  const float ego_w = static_cast<float>(config.ego_half_width_m);
  const auto keep = [&](const core::CloudPoint& p) {
    if (!(p.z_m >= z_min && p.z_m <= z_max)) return false;  // also drops NaN
    if (config.circular) {
      if (!(p.x_m * p.x_m + p.y_m * p.y_m <= r2)) return false;
    } else if (!(p.x_m >= x_min && p.x_m <= x_max && std::abs(p.y_m) <= y_half)) {
      return false;
    }
    return !(std::abs(p.x_m) < ego_l && std::abs(p.y_m) < ego_w);  // the ego's own body
  };
  CollectInOrder(cloud_ego.size(), kChunk, parts, out_ego,
                 [&](size_t begin, size_t end, Points3f& part) {
                   for (size_t i = begin; i < end; ++i) {
                     const core::CloudPoint& p = cloud_ego[i];
                     if (keep(p)) part.emplace_back(p.x_m, p.y_m, p.z_m);
                   }
                 });
}

void CropRegionOfInterest(const core::PointCloud& cloud_ego, const RoiConfig& config,
                          Points3f& out_ego) {
  std::vector<Points3f> parts;
  CropRegionOfInterest(cloud_ego, config, out_ego, parts);
}

namespace {

constexpr uint64_t kEmptyKey = ~uint64_t{0};

// 21 bits per axis (offset so negative indices pack): +-1M voxels covers any lidar range.
uint64_t PackVoxel(int64_t ix, int64_t iy, int64_t iz) {
  constexpr int64_t kOffset = int64_t{1} << 20;
  constexpr uint64_t kMask = (uint64_t{1} << 21) - 1;
  return (static_cast<uint64_t>(ix + kOffset) & kMask) |
         ((static_cast<uint64_t>(iy + kOffset) & kMask) << 21) |
         ((static_cast<uint64_t>(iz + kOffset) & kMask) << 42);
}

// floor(v) as an integer, inline (std::floor is a library call without SSE4.1); exact for the
// finite values of a region of interest.
int64_t FloorToInt(double v) {
  const auto i = static_cast<int64_t>(v);  // truncates towards zero
  return v < static_cast<double>(i) ? i - 1 : i;
}

uint64_t HashKey(uint64_t key) {
  key ^= key >> 33;
  key *= 0xff51afd7ed558ccdULL;
  key ^= key >> 33;
  return key;
}

}  // namespace

void VoxelDownsample(const Points3f& in_ego, const VoxelConfig& config, VoxelWorkspace& workspace,
                     Points3f& out_ego) {
  out_ego.clear();
  workspace.sums.clear();
  workspace.counts.clear();
  if (in_ego.empty()) return;
  const size_t n = in_ego.size();
  // Table size: a power of two at least twice the point count (load factor <= 0.5). It only
  // grows, and stays empty between calls: the entries a call fills are cleared at its end.
  size_t capacity = std::max<size_t>(workspace.table.size(), 1024);
  while (capacity < 2 * n) capacity *= 2;
  if (capacity != workspace.table.size()) workspace.table.assign(capacity, {kEmptyKey, 0});
  auto& table = workspace.table;
  const uint64_t mask = capacity - 1;
  const double inv_size = 1.0 / config.voxel_size_m;

  // 1. Every point's key and home entry, so that the probes below can prefetch ahead. The home
  //    keeps 4 x 4 voxel columns together (16 adjacent entries, 4 cache lines): the points of
  //    neighbouring lidar columns fall into neighbouring voxels, so their probes mostly hit the
  //    cache; the blocks themselves are spread by the hash. In parallel over fixed chunks.
  workspace.point_keys.resize(n);
  workspace.point_home.resize(n);
  ForEachChunk(n, kChunk, [&](size_t, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const Eigen::Vector3f& p = in_ego[i];
      const int64_t ix = FloorToInt(p.x() * inv_size), iy = FloorToInt(p.y() * inv_size),
                    iz = FloorToInt(p.z() * inv_size);
      workspace.point_keys[i] = PackVoxel(ix, iy, iz);
      const uint64_t block = HashKey(PackVoxel(ix >> 2, iy >> 2, iz));
      workspace.point_home[i] = static_cast<uint32_t>(
          ((block << 4) | static_cast<uint64_t>((ix & 3) << 2 | (iy & 3))) & mask);
    }
  });

  // 2. Sums in input order. The lidar's points arrive column by column, so a point often falls
  //    into the voxel of the one before: that voxel is remembered and the table not probed.
  constexpr size_t kPrefetchAhead = 12;
  workspace.used.clear();
  uint64_t last_key = kEmptyKey;
  size_t last_slot = 0;
  for (size_t i = 0; i < n; ++i) {
    if (i + kPrefetchAhead < n)
      __builtin_prefetch(&table[workspace.point_home[i + kPrefetchAhead]]);
    const uint64_t key = workspace.point_keys[i];
    if (key != last_key) {
      uint64_t h = workspace.point_home[i];
      while (table[h].key != kEmptyKey && table[h].key != key) h = (h + 1) & mask;
      if (table[h].key == kEmptyKey) {
        table[h] = {key, static_cast<int32_t>(workspace.sums.size())};
        workspace.used.push_back(static_cast<uint32_t>(h));
        workspace.sums.push_back(Eigen::Vector3d::Zero());
        workspace.counts.push_back(0);
      }
      last_key = key;
      last_slot = static_cast<size_t>(table[h].slot);
    }
    workspace.sums[last_slot] += in_ego[i].cast<double>();
    ++workspace.counts[last_slot];
  }
  for (const uint32_t h : workspace.used) table[h].key = kEmptyKey;

  // 3. The means, in parallel over fixed chunks of voxels.
  out_ego.resize(workspace.sums.size());
  ForEachChunk(out_ego.size(), kChunk, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v)
      out_ego[v] = (workspace.sums[v] / workspace.counts[v]).cast<float>();
  });
}

}  // namespace jointsim::perception

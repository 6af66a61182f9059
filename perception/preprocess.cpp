#include "perception/preprocess.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "perception/parallel.h"

namespace jointsim::perception {

namespace {

constexpr size_t kChunk = 4096;  ///< points per parallel chunk (fixed: never the thread count)

}  // namespace

void CropRegionOfInterest(std::span<const core::CloudPoint> points, const RoiConfig& config,
                          Points3f& out_ego) {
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
  for (const core::CloudPoint& p : points)
    if (keep(p)) out_ego.emplace_back(p.x_m, p.y_m, p.z_m);
}

void CropRegionOfInterest(const core::PointCloud& cloud_ego, const RoiConfig& config,
                          Points3f& out_ego, std::vector<Points3f>& parts) {
  CollectInOrder(
      cloud_ego.size(), kChunk, parts, out_ego, [&](size_t begin, size_t end, Points3f& part) {
        CropRegionOfInterest(
            std::span<const core::CloudPoint>(cloud_ego).subspan(begin, end - begin), config, part);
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

void VoxelBegin(size_t max_points, VoxelWorkspace& workspace) {
  workspace.sums.clear();
  workspace.counts.clear();
  workspace.used.clear();
  // Table size: a power of two at least twice the point count (load factor <= 0.5). It only
  // grows, and stays empty between calls: the entries a call fills are cleared at its end.
  size_t capacity = std::max<size_t>(workspace.table.size(), 1024);
  while (capacity < 2 * max_points) capacity *= 2;
  if (capacity != workspace.table.size()) workspace.table.assign(capacity, {kEmptyKey, 0});
}

// Every point's key and home entry, so that the probes of VoxelAdd can prefetch ahead. The home
// keeps 4 x 4 voxel columns together (16 adjacent entries, 4 cache lines): the points of
// neighbouring lidar columns fall into neighbouring voxels, so their probes mostly hit the
// cache; the blocks themselves are spread by the hash.
void VoxelKeys(std::span<const Eigen::Vector3f> points, const VoxelConfig& config,
               const VoxelWorkspace& workspace, uint64_t* keys, uint32_t* homes) {
  const uint64_t mask = workspace.table.size() - 1;
  const double inv_size = 1.0 / config.voxel_size_m;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    const int64_t ix = FloorToInt(p.x() * inv_size), iy = FloorToInt(p.y() * inv_size),
                  iz = FloorToInt(p.z() * inv_size);
    keys[i] = PackVoxel(ix, iy, iz);
    const uint64_t block = HashKey(PackVoxel(ix >> 2, iy >> 2, iz));
    homes[i] = static_cast<uint32_t>(
        ((block << 4) | static_cast<uint64_t>((ix & 3) << 2 | (iy & 3))) & mask);
  }
}

// The sums, in input order. The lidar's points arrive column by column, so a point often falls
// into the voxel of the one before: that voxel is remembered and the table not probed.
void VoxelAdd(std::span<const Eigen::Vector3f> points, const uint64_t* keys, const uint32_t* homes,
              VoxelWorkspace& workspace) {
  constexpr size_t kPrefetchAhead = 12;
  auto& table = workspace.table;
  const uint64_t mask = table.size() - 1;
  const size_t n = points.size();
  uint64_t last_key = kEmptyKey;
  size_t last_slot = 0;
  for (size_t i = 0; i < n; ++i) {
    if (i + kPrefetchAhead < n) __builtin_prefetch(&table[homes[i + kPrefetchAhead]]);
    const uint64_t key = keys[i];
    if (key != last_key) {
      uint64_t h = homes[i];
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
    workspace.sums[last_slot] += points[i].cast<double>();
    ++workspace.counts[last_slot];
  }
}

void VoxelFinish(VoxelWorkspace& workspace, Points3f& out_ego) {
  for (const uint32_t h : workspace.used) workspace.table[h].key = kEmptyKey;
  // The means, in parallel over fixed chunks of voxels.
  out_ego.resize(workspace.sums.size());
  ForEachChunk(out_ego.size(), kChunk, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v)
      out_ego[v] = (workspace.sums[v] / workspace.counts[v]).cast<float>();
  });
}

void VoxelDownsample(const Points3f& in_ego, const VoxelConfig& config, VoxelWorkspace& workspace,
                     Points3f& out_ego) {
  const size_t n = in_ego.size();
  VoxelBegin(n, workspace);
  workspace.point_keys.resize(n);
  workspace.point_home.resize(n);
  ForEachChunk(n, kChunk, [&](size_t, size_t begin, size_t end) {
    VoxelKeys(std::span<const Eigen::Vector3f>(in_ego).subspan(begin, end - begin), config,
              workspace, workspace.point_keys.data() + begin, workspace.point_home.data() + begin);
  });
  VoxelAdd(in_ego, workspace.point_keys.data(), workspace.point_home.data(), workspace);
  VoxelFinish(workspace, out_ego);
}

}  // namespace jointsim::perception

#pragma once
// Stage 1 (paper, "Down-sampling"): a bird's-eye-view region of interest around the ego, then
// voxel down-sampling. Both run in the ego frame (x forward, y left, z up from the ground).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/point_cloud.h"

namespace jointsim::perception {

using Points3f = std::vector<Eigen::Vector3f>;  ///< ego frame, metres

struct RoiConfig {
  bool circular = true;          ///< true: a disc of radius_m; false: the rectangle below
  double radius_m = 60.0;        ///< BEV radius around the ego (circular only): R = 50 m
                                 ///< evaluated, and room for a box whose centre is there
  double x_min_m = -30.0;        ///< behind the ego (rectangle)
  double x_max_m = 45.0;         ///< ahead: beyond the braking distance at 15 m/s (~33 m)
  double y_half_width_m = 30.0;  ///< to each side (rectangle)
  double z_min_m = -1.0;         ///< below the ground near the ego, to keep ground for RANSAC
  double z_max_m = 2.1;          ///< below tree canopies (their undersides merge with trunks);
                                 ///< a van's box is as well fitted from its lower 2.1 m
  /// The ego's own body is cut out (a box centred on the origin).
  double ego_half_length_m = 2.6;
  double ego_half_width_m = 1.1;
};

struct VoxelConfig {
  double voxel_size_m = 0.15;  ///< cube edge; ~the ring spacing at 20 m, keeps boxes accurate
};

/// Keeps the points inside the region of interest, in input order. Runs in parallel (the
/// caller's TBB arena) over fixed chunks; `parts` holds the chunks' results between calls.
void CropRegionOfInterest(const core::PointCloud& cloud_ego, const RoiConfig& config,
                          Points3f& out_ego, std::vector<Points3f>& parts);
void CropRegionOfInterest(const core::PointCloud& cloud_ego, const RoiConfig& config,
                          Points3f& out_ego);
/// The same for a piece of a cloud, appending its kept points to out_ego (one thread).
void CropRegionOfInterest(std::span<const core::CloudPoint> points, const RoiConfig& config,
                          Points3f& out_ego);

/// Buffers of the voxel filter, kept by the caller between frames so that a warmed-up filter
/// does not allocate.
struct VoxelWorkspace {
  struct Entry {
    uint64_t key;  ///< packed voxel key, or empty
    int32_t slot;  ///< output index of the voxel
  };
  std::vector<Entry> table;          ///< open addressing; empty between calls
  std::vector<uint64_t> point_keys;  ///< per input point: its voxel's packed key
  std::vector<uint32_t> point_home;  ///< per input point: its key's home entry in the table
  std::vector<uint32_t> used;        ///< table entries filled by this call (cleared after it)
  std::vector<Eigen::Vector3d> sums;
  std::vector<int32_t> counts;
};

/// Voxel down-sampling: one point per occupied voxel, the mean of its points (summed in input
/// order). Voxels are emitted in the order their first point arrives, so the result never
/// depends on the hash or the table's size. The keys and the means are found in parallel over
/// fixed chunks (the caller's TBB arena); the sums run serially, in input order. A partitioned
/// parallel version of the sums (hash partitions filled on separate threads) was slower on 2
/// threads than this on one: the table probes are bound by memory, not by arithmetic. So each
/// point's table entry is prefetched a few points ahead of its probe, and the table keeps
/// neighbouring voxels in neighbouring entries.
void VoxelDownsample(const Points3f& in_ego, const VoxelConfig& config, VoxelWorkspace& workspace,
                     Points3f& out_ego);

/// VoxelDownsample fed in pieces, for a caller that produces the points piece by piece:
/// VoxelBegin with at most how many points will come; VoxelKeys for each piece (any thread,
/// once VoxelBegin returned) into the caller's keys and homes; VoxelAdd for each piece in input
/// order (one thread at a time); VoxelFinish for the means. The output is VoxelDownsample's on
/// the pieces joined, bit for bit (which pieces, and the table's size, change nothing).
void VoxelBegin(size_t max_points, VoxelWorkspace& workspace);
void VoxelKeys(std::span<const Eigen::Vector3f> points, const VoxelConfig& config,
               const VoxelWorkspace& workspace, uint64_t* keys, uint32_t* homes);
void VoxelAdd(std::span<const Eigen::Vector3f> points, const uint64_t* keys, const uint32_t* homes,
              VoxelWorkspace& workspace);
void VoxelFinish(VoxelWorkspace& workspace, Points3f& out_ego);

}  // namespace jointsim::perception

#pragma once
// Stage 3 (paper, "Vehicle Instancing"): DBSCAN (Ester et al. 1996) on the non-ground points,
// computed on a grid (Gunawan 2013): cells of side eps / sqrt(3) (a counting sort of the points),
// so that every point of a cell with min_points points is a core point without a query and the
// core points of a cell form one set; cells join when a pair of their core points is within eps.

#include <array>
#include <cstdint>
#include <vector>

#include "perception/preprocess.h"

namespace jointsim::perception {

struct DbscanConfig {
  double eps_m = 0.8;  ///< neighbourhood radius: well below the 1.5 m between parked cars,
                       ///< above the column spacing of car sides seen obliquely within 20 m
  int min_points = 5;  ///< neighbours within eps (the point itself included) of a core point
  bool use_z = true;   ///< 3-D distance; false clusters in bird's-eye view
  int max_grid_cells = 1 << 22;  ///< cells grow (losing the one-cell shortcuts, not exactness)
                                 ///< when the extent would need more
};

inline constexpr int32_t kNoise = -1;

/// Clusters numbered in the order of their lowest-index core point; indices ascend within each
/// cluster. The result depends only on the points and their order.
struct Clusters {
  std::vector<int32_t> labels;   ///< per point: cluster index or kNoise
  std::vector<int32_t> offsets;  ///< cluster c is indices[offsets[c] .. offsets[c + 1])
  std::vector<int32_t> indices;  ///< point indices grouped by cluster
  int size() const { return offsets.empty() ? 0 : static_cast<int>(offsets.size()) - 1; }
  int ClusterSize(int c) const {
    return offsets[static_cast<size_t>(c) + 1] - offsets[static_cast<size_t>(c)];
  }
};

/// Buffers kept by the caller between frames.
struct DbscanWorkspace {
  std::vector<int32_t> cell_of_point;
  std::vector<int32_t> occupied_start;   ///< per non-empty cell: its first position in cell order
  std::vector<int32_t> occupied_index;   ///< by cell: its index in occupied (only non-empty cells
                                         ///< are written or read: never cleared, so no per-frame
                                         ///< cost grows with the grid's extent)
  std::vector<int32_t> cell_points;      ///< original index of each point in cell order
  std::vector<int32_t> sorted_of_point;  ///< position in cell order of each original point
  std::vector<float> xs, ys, zs;         ///< coordinates in cell order (contiguous scans)
  std::vector<std::array<int, 3>> offset_rows;  ///< cells that can hold points within eps, as
                                                ///< runs along x: dz, dy, reach in x
  std::vector<uint64_t> occupancy;              ///< one bit per cell: it holds a point
  std::vector<int32_t> occupied;                ///< the non-empty cells, ascending
  std::vector<int32_t> occupied_of_sorted;      ///< by position in cell order: index in occupied
  std::vector<int32_t> neighbour_start;         ///< per occupied cell: its list in neighbours
  std::vector<int32_t> neighbours;              ///< non-empty neighbour cells (their indices
                                                ///< in occupied), ascending
  std::vector<std::vector<int32_t>> neighbour_parts;
  std::vector<char> is_core;        ///< by position in cell order
  std::vector<int32_t> parent;      ///< union-find over positions in cell order
  std::vector<int32_t> first_core;  ///< per non-empty cell: its first core point, or -1
  std::vector<int32_t> sorted_labels;
  std::vector<int32_t> queue;
};

/// Rebuilds clusters.offsets and clusters.indices from clusters.labels (labels in [0, count) or
/// kNoise) by a counting sort, so indices ascend within each cluster; `cursor` is a buffer.
void GroupByLabel(int count, std::vector<int32_t>& cursor, Clusters& clusters);

/// Runs DBSCAN; `clusters` is overwritten (its buffers are reused).
void Dbscan(const Points3f& points, const DbscanConfig& config, DbscanWorkspace& workspace,
            Clusters& clusters);

}  // namespace jointsim::perception

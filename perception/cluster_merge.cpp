#include "perception/cluster_merge.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jointsim::perception {
namespace {

using Extent = ClusterMergeWorkspace::Extent;

Extent Union(const Extent& a, const Extent& b) {
  return {std::min(a.x_min, b.x_min), std::max(a.x_max, b.x_max), std::min(a.y_min, b.y_min),
          std::max(a.y_max, b.y_max), std::min(a.z_min, b.z_min), std::max(a.z_max, b.z_max)};
}

double Range(const Extent& e) {
  return std::hypot(0.5 * (static_cast<double>(e.x_min) + e.x_max),
                    0.5 * (static_cast<double>(e.y_min) + e.y_max));
}

bool Stacked(const Extent& a, const Extent& b, const ClusterMergeConfig& config) {
  if (Range(a) < config.min_range_m || Range(b) < config.min_range_m) return false;
  const double overlap_z =
      static_cast<double>(std::min(a.z_max, b.z_max)) - std::max(a.z_min, b.z_min);
  if (overlap_z > config.max_overlap_z_m || -overlap_z > config.max_gap_z_m) return false;
  const Extent& lower = a.z_min <= b.z_min ? a : b;
  if (lower.z_max > config.max_lower_top_m) return false;
  const double gap_x =
      std::max(0.0, static_cast<double>(std::max(a.x_min, b.x_min)) - std::min(a.x_max, b.x_max));
  const double gap_y =
      std::max(0.0, static_cast<double>(std::max(a.y_min, b.y_min)) - std::min(a.y_max, b.y_max));
  if (gap_x * gap_x + gap_y * gap_y > config.max_gap_xy_m * config.max_gap_xy_m) return false;
  const Extent u = Union(a, b);
  const double dx = static_cast<double>(u.x_max) - u.x_min;
  const double dy = static_cast<double>(u.y_max) - u.y_min;
  return dx * dx + dy * dy <= config.max_extent_m * config.max_extent_m;
}

int32_t Find(std::vector<int32_t>& parent, int32_t i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}

}  // namespace

int MergeStackedClusters(const Points3f& points, const ClusterMergeConfig& config,
                         ClusterMergeWorkspace& ws, Clusters& clusters) {
  const int n = clusters.size();
  if (!config.enabled || n < 2) return 0;
  const auto count = static_cast<size_t>(n);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  ws.extents.assign(count, Extent{kInf, -kInf, kInf, -kInf, kInf, -kInf});
  for (size_t c = 0; c < count; ++c) {
    Extent& e = ws.extents[c];
    for (int32_t k = clusters.offsets[c]; k < clusters.offsets[c + 1]; ++k) {
      const Eigen::Vector3f& p =
          points[static_cast<size_t>(clusters.indices[static_cast<size_t>(k)])];
      e.x_min = std::min(e.x_min, p.x());
      e.x_max = std::max(e.x_max, p.x());
      e.y_min = std::min(e.y_min, p.y());
      e.y_max = std::max(e.y_max, p.y());
      e.z_min = std::min(e.z_min, p.z());
      e.z_max = std::max(e.z_max, p.z());
    }
  }
  // Join in a fixed order (pairs by ascending index), testing the sets' extents so far: the
  // joined sets depend only on the clusters.
  ws.parent.resize(count);
  for (size_t c = 0; c < count; ++c) ws.parent[c] = static_cast<int32_t>(c);
  int joins = 0;
  for (int32_t i = 0; i < n; ++i) {
    for (int32_t j = i + 1; j < n; ++j) {
      const int32_t ri = Find(ws.parent, i), rj = Find(ws.parent, j);
      if (ri == rj) continue;
      const Extent& a = ws.extents[static_cast<size_t>(ri)];
      const Extent& b = ws.extents[static_cast<size_t>(rj)];
      if (!Stacked(a, b, config)) continue;
      const int32_t root = std::min(ri, rj), other = std::max(ri, rj);
      ws.extents[static_cast<size_t>(root)] = Union(a, b);
      ws.parent[static_cast<size_t>(other)] = root;
      ++joins;
    }
  }
  if (joins == 0) return 0;

  // Renumber: a set takes the place of its first member (its root, the lowest index).
  ws.new_index.assign(count, -1);
  int32_t sets = 0;
  for (size_t c = 0; c < count; ++c) {
    const auto root = static_cast<size_t>(Find(ws.parent, static_cast<int32_t>(c)));
    if (root == c) ws.new_index[c] = sets++;
  }
  for (size_t c = 0; c < count; ++c)
    ws.new_index[c] = ws.new_index[static_cast<size_t>(Find(ws.parent, static_cast<int32_t>(c)))];
  // Each point's new label, then the sets' indices in ascending point order.
  for (int32_t& label : clusters.labels)
    if (label != kNoise) label = ws.new_index[static_cast<size_t>(label)];
  GroupByLabel(sets, ws.cursor, clusters);
  return joins;
}

}  // namespace jointsim::perception

#pragma once
// Stage 3b: clusters stacked one above the other are one object. A car's windows return little
// (glass: materials.h); near the sensor its pillars still join body and roof, but from about
// 25 m the sparse columns miss them and the rays see the body below the windows and the roof
// above them as two clusters a window's height apart. Neither alone is a vehicle (the body is
// too low, the roof floats); together they are. Two clusters are joined when both are at least
// min_range_m away (nearer, every object is dense enough to be whole, and a truck's bumper
// stays apart from its box), one lies above the other (their height ranges overlap by little,
// with a gap of at most max_gap_z_m between them), the lower one ends below max_lower_top_m (a body
// below its windows: a whole car under a tree or beside a fence top keeps its own box), their
// bird's-eye extents are within max_gap_xy_m, and the joined extent stays the size of a vehicle (so
// a hedge is never joined to the canopy beside it).

#include <cstdint>
#include <vector>

#include "perception/dbscan.h"
#include "perception/preprocess.h"

namespace jointsim::perception {

struct ClusterMergeConfig {
  bool enabled = true;
  double min_range_m = 15.0;      ///< both clusters' bounding-box centres this far from the ego
  double max_gap_z_m = 0.7;       ///< the window band between body and roof, and a margin
  double max_overlap_z_m = 0.15;  ///< stacked: their height ranges overlap by this at most
  double max_lower_top_m = 1.2;   ///< the lower one's top at most (ego z): a car's beltline is
                                  ///< about 1 m up; one reaching 1.3 m is a vehicle already
  double max_gap_xy_m = 2.0;      ///< the roof is set back from the side the rays hit (a
                                  ///< car's from its rear: its boot and rear window)
  double max_extent_m = 8.0;      ///< the joined bird's-eye bounding box's diagonal at most
};

/// Buffers kept by the caller between frames.
struct ClusterMergeWorkspace {
  struct Extent {
    float x_min, x_max, y_min, y_max, z_min, z_max;
  };
  std::vector<Extent> extents;  ///< per cluster, then per joined set (at its root)
  std::vector<int32_t> parent;  ///< union-find over clusters
  std::vector<int32_t> new_index;
  std::vector<int32_t> cursor;
};

/// Joins stacked clusters in place. The joined cluster takes the place of its first member, so
/// clusters stay numbered in the order of their first member and indices ascend within each;
/// the result depends only on the points and the clusters. Returns the number of joins.
int MergeStackedClusters(const Points3f& points, const ClusterMergeConfig& config,
                         ClusterMergeWorkspace& workspace, Clusters& clusters);

}  // namespace jointsim::perception

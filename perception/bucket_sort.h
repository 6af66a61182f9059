#pragma once
// A stable counting sort of indices by an integer key: the grouping behind the pipeline's grids
// (points by cell, by azimuth bin) and its clusters (points by label).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace jointsim::perception {

/// Groups the indices i of `keys` by keys[i] in [0, buckets); negative keys are left out.
/// Bucket b holds order[start[b] .. start[b + 1]), indices ascending. `cursor` is scratch; all
/// three keep their capacity between calls.
inline void BucketByKey(std::span<const int32_t> keys, size_t buckets, std::vector<int32_t>& start,
                        std::vector<int32_t>& order, std::vector<int32_t>& cursor) {
  start.assign(buckets + 1, 0);
  for (const int32_t key : keys)
    if (key >= 0) ++start[static_cast<size_t>(key) + 1];
  for (size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  order.resize(static_cast<size_t>(start[buckets]));
  cursor.assign(start.begin(), start.end() - 1);
  for (size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] >= 0)
      order[static_cast<size_t>(cursor[static_cast<size_t>(keys[i])]++)] = static_cast<int32_t>(i);
  }
}

}  // namespace jointsim::perception

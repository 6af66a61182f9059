#include "perception/dbscan.h"

#include <algorithm>
#include <cmath>

#include "perception/bucket_sort.h"
#include "perception/parallel.h"

namespace jointsim::perception {

namespace {

constexpr size_t kPointChunk = 1024;    ///< points per parallel task (never the thread count)
constexpr size_t kOccupiedChunk = 128;  ///< non-empty cells per parallel task

// Grid DBSCAN (Gunawan 2013, "A faster algorithm for DBSCAN", in 3-D): cells of side
// eps / sqrt(3) (eps / sqrt(2) in bird's-eye view), so any two points of a cell are neighbours.
// A cell holding min_points points makes all of them core points without a query, and all core
// points of a cell belong to one cluster; neighbouring cells join when any pair of their core
// points is within eps. The result is DBSCAN's: the same noise and the same partition of the
// core points; a border point joins the cluster of a core neighbour.
struct Grid {
  float x0 = 0.0f, y0 = 0.0f, z0 = 0.0f, inv_cell = 1.0f;
  int nx = 1, ny = 1, nz = 1;
  bool dense_cells_are_cliques = true;  ///< false when max_grid_cells forced larger cells
  int Index(int ix, int iy, int iz) const { return (iz * ny + iy) * nx + ix; }
  int Cell(float v, float v0, int n) const {
    return std::clamp(static_cast<int>((v - v0) * inv_cell), 0, n - 1);
  }
};

// The grid's cell size and extent over the points: cells of slightly below eps / sqrt(d), so
// that float rounding never separates a cell's points by more than eps, doubled while the grid
// would have more than max_grid_cells cells. Returns the cell size (m).
double SizeGrid(const Points3f& points, const DbscanConfig& config, Grid& grid) {
  Eigen::Vector3f lo = points[0], hi = points[0];
  for (const Eigen::Vector3f& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (!config.use_z) lo.z() = hi.z() = 0.0f;
  const double dims = config.use_z ? 3.0 : 2.0;
  double cell = config.eps_m / std::sqrt(dims) * (1.0 - 1e-4);
  const auto cells_for = [&](double c) {
    return ((hi.x() - lo.x()) / c + 1.0) * ((hi.y() - lo.y()) / c + 1.0) *
           ((hi.z() - lo.z()) / c + 1.0);
  };
  while (cells_for(cell) > config.max_grid_cells) {
    cell *= 2.0;
    grid.dense_cells_are_cliques = false;
  }
  grid.x0 = lo.x();
  grid.y0 = lo.y();
  grid.z0 = lo.z();
  grid.inv_cell = static_cast<float>(1.0 / cell);
  grid.nx = static_cast<int>((hi.x() - lo.x()) / cell) + 1;
  grid.ny = static_cast<int>((hi.y() - lo.y()) / cell) + 1;
  grid.nz = static_cast<int>((hi.z() - lo.z()) / cell) + 1;
  return cell;
}

// Counting sort of the points into cells (x fastest, then y, then z), coordinates copied into
// cell order. Only the non-empty cells are counted: they come from the occupancy bitmap in
// ascending order, so the work per frame grows with the points, not with the grid's extent.
void SortIntoCells(const Points3f& points, const DbscanConfig& config, const Grid& grid,
                   DbscanWorkspace& ws) {
  const size_t n = points.size();
  const size_t cells =
      static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny) * static_cast<size_t>(grid.nz);
  ws.occupancy.assign((cells + 63) / 64, 0);
  if (ws.occupied_index.size() < cells) ws.occupied_index.resize(cells);
  ws.cell_of_point.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = points[i];
    const int c = grid.Index(grid.Cell(p.x(), grid.x0, grid.nx), grid.Cell(p.y(), grid.y0, grid.ny),
                             config.use_z ? grid.Cell(p.z(), grid.z0, grid.nz) : 0);
    ws.cell_of_point[i] = c;
    ws.occupancy[static_cast<size_t>(c) >> 6] |= uint64_t{1} << (c & 63);
  }
  ws.occupied.clear();
  for (size_t w = 0; w < ws.occupancy.size(); ++w) {
    for (uint64_t bits = ws.occupancy[w]; bits != 0; bits &= bits - 1) {
      const size_t c = 64 * w + static_cast<size_t>(__builtin_ctzll(bits));
      ws.occupied_index[c] = static_cast<int32_t>(ws.occupied.size());
      ws.occupied.push_back(static_cast<int32_t>(c));
    }
  }
  const size_t m = ws.occupied.size();
  ws.occupied_start.assign(m + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    ++ws.occupied_start[static_cast<size_t>(
                            ws.occupied_index[static_cast<size_t>(ws.cell_of_point[i])]) +
                        1];
  }
  for (size_t o = 0; o < m; ++o) ws.occupied_start[o + 1] += ws.occupied_start[o];
  ws.cell_points.resize(n);
  ws.sorted_of_point.resize(n);
  ws.xs.resize(n);
  ws.ys.resize(n);
  ws.zs.resize(n);
  ws.queue.assign(ws.occupied_start.begin(), ws.occupied_start.end() - 1);  // fill cursors
  for (size_t i = 0; i < n; ++i) {
    const auto o = static_cast<size_t>(ws.occupied_index[static_cast<size_t>(ws.cell_of_point[i])]);
    const auto k = static_cast<size_t>(ws.queue[o]++);
    ws.cell_points[k] = static_cast<int32_t>(i);
    ws.sorted_of_point[i] = static_cast<int32_t>(k);
    ws.xs[k] = points[i].x();
    ws.ys[k] = points[i].y();
    ws.zs[k] = config.use_z ? points[i].z() : 0.0f;
  }
}

// Offsets to every cell whose nearest point can be within eps (with a margin for rounding).
void NeighbourOffsets(const DbscanConfig& config, double cell, DbscanWorkspace& ws) {
  const int reach = static_cast<int>(std::ceil(config.eps_m / cell));
  const int reach_z = config.use_z ? reach : 0;
  const double limit2 = config.eps_m * config.eps_m * (1.0 + 1e-3);
  ws.offset_rows.clear();
  for (int dz = -reach_z; dz <= reach_z; ++dz) {
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const auto gap = [cell](int d) { return std::max(std::abs(d) - 1, 0) * cell; };
        if (gap(dx) * gap(dx) + gap(dy) * gap(dy) + gap(dz) * gap(dz) <= limit2) {
          // The kept dx of a (dz, dy) form a symmetric run (the gap grows with |dx|).
          if (ws.offset_rows.empty() || ws.offset_rows.back()[0] != dz ||
              ws.offset_rows.back()[1] != dy) {
            ws.offset_rows.push_back({dz, dy, -dx});
          }
        }
      }
    }
  }
}

Grid BuildGrid(const Points3f& points, const DbscanConfig& config, DbscanWorkspace& ws) {
  Grid grid;
  const double cell = SizeGrid(points, config, grid);
  SortIntoCells(points, config, grid, ws);
  NeighbourOffsets(config, cell, ws);
  return grid;
}

int32_t Find(std::vector<int32_t>& parent, int32_t a) {
  while (parent[static_cast<size_t>(a)] != a) {
    parent[static_cast<size_t>(a)] = parent[static_cast<size_t>(parent[static_cast<size_t>(a)])];
    a = parent[static_cast<size_t>(a)];
  }
  return a;
}

// Union by the smaller root (so the result never depends on the order of the unions).
void Union(std::vector<int32_t>& parent, int32_t a, int32_t b) {
  a = Find(parent, a);
  b = Find(parent, b);
  if (a < b) {
    parent[static_cast<size_t>(b)] = a;
  } else if (b < a) {
    parent[static_cast<size_t>(a)] = b;
  }
}

// Calls visit(c2) for every non-empty neighbour cell c2 of cell (ix, iy, iz), the cell itself
// included, in a fixed order: by dz, then dy, then dx (so by ascending cell index, and so by
// ascending index in occupied). The offsets come in rows along x, each read from the occupancy
// bitmap, one bit per cell.
template <typename Visit>
void ForNeighbourCells(const Grid& grid, const DbscanWorkspace& ws, int ix, int iy, int iz,
                       Visit&& visit) {
  for (const auto& row : ws.offset_rows) {  // {dz, dy, reach in x}
    const int y = iy + row[1], z = iz + row[0];
    if (y < 0 || z < 0 || y >= grid.ny || z >= grid.nz) continue;
    const size_t row_cell = static_cast<size_t>(z * grid.ny + y) * static_cast<size_t>(grid.nx);
    const int x_begin = std::max(0, ix - row[2]);
    const size_t first = row_cell + static_cast<size_t>(x_begin);
    const auto length = static_cast<size_t>(std::min(grid.nx - 1, ix + row[2]) - x_begin + 1);
    if (length >= 64) {  // more cells than a word's bits (not at a reach of 2): one by one
      for (size_t c = first; c < first + length; ++c)
        if (ws.occupancy[c >> 6] >> (c & 63) & 1) visit(c);
      continue;
    }
    // The run's bits from at most two words, then its set bits in ascending order.
    const size_t word = first >> 6, shift = first & 63;
    uint64_t bits = ws.occupancy[word] >> shift;
    if (shift + length > 64) bits |= ws.occupancy[word + 1] << (64 - shift);
    for (bits &= (uint64_t{1} << length) - 1; bits != 0; bits &= bits - 1)
      visit(first + static_cast<size_t>(__builtin_ctzll(bits)));
  }
}

void CellCoords(const Grid& grid, int32_t c, int* ix, int* iy, int* iz) {
  *ix = c % grid.nx;
  *iy = (c / grid.nx) % grid.ny;
  *iz = c / (grid.nx * grid.ny);
}

// For each non-empty cell (by its index in occupied), its non-empty neighbour cells (itself
// included) as indices in occupied, ascending. The passes below walk these lists: most of a
// sparse cloud's neighbour cells are empty, and each list is found once, not once per point.
// Found in parallel over fixed chunks of cells, concatenated in cell order.
void ListNeighbours(const Grid& grid, DbscanWorkspace& ws) {
  const size_t m = ws.occupied.size();
  ws.occupied_of_sorted.resize(ws.cell_points.size());
  ws.neighbour_start.assign(m + 1, 0);
  CollectInOrder(m, kOccupiedChunk, ws.neighbour_parts, ws.neighbours,
                 [&](size_t begin, size_t end, std::vector<int32_t>& part) {
                   for (size_t o = begin; o < end; ++o) {
                     std::fill(ws.occupied_of_sorted.begin() + ws.occupied_start[o],
                               ws.occupied_of_sorted.begin() + ws.occupied_start[o + 1],
                               static_cast<int32_t>(o));
                     const size_t before = part.size();
                     int ix, iy, iz;
                     CellCoords(grid, ws.occupied[o], &ix, &iy, &iz);
                     ForNeighbourCells(grid, ws, ix, iy, iz,
                                       [&](size_t c2) { part.push_back(ws.occupied_index[c2]); });
                     ws.neighbour_start[o + 1] = static_cast<int32_t>(part.size() - before);
                   }
                 });
  for (size_t o = 0; o < m; ++o) ws.neighbour_start[o + 1] += ws.neighbour_start[o];
}

// Calls visit(o2) for the non-empty neighbour cells of the o-th non-empty cell (itself
// included; o2 their indices in occupied), in ascending order; stops when visit returns true.
template <typename Visit>
void ForListedNeighbours(const DbscanWorkspace& ws, size_t o, Visit&& visit) {
  for (int32_t n = ws.neighbour_start[o]; n < ws.neighbour_start[o + 1]; ++n) {
    if (visit(static_cast<size_t>(ws.neighbours[static_cast<size_t>(n)]))) return;
  }
}

float Distance2(const DbscanWorkspace& ws, int32_t a, int32_t b) {
  const auto i = static_cast<size_t>(a), j = static_cast<size_t>(b);
  const float dx = ws.xs[i] - ws.xs[j], dy = ws.ys[i] - ws.ys[j], dz = ws.zs[i] - ws.zs[j];
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

void GroupByLabel(int count, std::vector<int32_t>& cursor, Clusters& clusters) {
  BucketByKey(clusters.labels, static_cast<size_t>(count), clusters.offsets, clusters.indices,
              cursor);
}

void Dbscan(const Points3f& points, const DbscanConfig& config, DbscanWorkspace& ws,
            Clusters& clusters) {
  clusters.labels.assign(points.size(), kNoise);
  clusters.offsets.assign(1, 0);
  clusters.indices.clear();
  if (points.empty()) return;
  const Grid grid = BuildGrid(points, config, ws);
  const auto eps2 = static_cast<float>(config.eps_m * config.eps_m);
  const int32_t min_points = config.min_points;
  const auto n = static_cast<int32_t>(points.size());
  ListNeighbours(grid, ws);
  const size_t occupied = ws.occupied.size();

  // 1. Core points (indexed by sorted position): a full cell of a clique grid makes them all.
  //    Cells are independent: in parallel, over fixed chunks of the non-empty cells.
  ws.is_core.assign(static_cast<size_t>(n), 0);
  ForEachChunk(occupied, kOccupiedChunk, [&](size_t, size_t first, size_t last) {
    for (size_t o = first; o < last; ++o) {
      const int32_t begin = ws.occupied_start[o];
      const int32_t end = ws.occupied_start[o + 1];
      if (grid.dense_cells_are_cliques && end - begin >= min_points) {
        std::fill(ws.is_core.begin() + begin, ws.is_core.begin() + end, 1);
        continue;
      }
      for (int32_t k = begin; k < end; ++k) {
        int32_t count = 0;
        ForListedNeighbours(ws, o, [&](size_t o2) {
          for (int32_t j = ws.occupied_start[o2]; j < ws.occupied_start[o2 + 1]; ++j) {
            if (Distance2(ws, k, j) <= eps2 && ++count >= min_points) return true;
          }
          return false;
        });
        ws.is_core[static_cast<size_t>(k)] = count >= min_points ? 1 : 0;
      }
    }
  });

  // 2. Core points into clusters: union-find over sorted positions. In a clique grid all core
  //    points of a cell are one set, and one core pair within eps joins two cells' sets.
  ws.parent.resize(static_cast<size_t>(n));
  for (int32_t k = 0; k < n; ++k) ws.parent[static_cast<size_t>(k)] = k;
  ws.first_core.assign(occupied, -1);
  for (size_t o = 0; o < occupied; ++o) {
    for (int32_t k = ws.occupied_start[o]; k < ws.occupied_start[o + 1]; ++k) {
      if (!ws.is_core[static_cast<size_t>(k)]) continue;
      if (ws.first_core[o] < 0) {
        ws.first_core[o] = k;
      } else if (grid.dense_cells_are_cliques) {
        Union(ws.parent, ws.first_core[o], k);
      }
    }
  }
  // In a clique grid, a cell's core points are one set whose root (its least member: the unions
  // are by the smaller root) is kept while the cell's neighbours are joined to it; it changes
  // only with this loop's own unions.
  const auto join_cliques = [&](size_t o, size_t o2, int32_t& root) {
    if (root == Find(ws.parent, ws.first_core[o2])) return;
    for (int32_t k = ws.first_core[o]; k < ws.occupied_start[o + 1]; ++k) {
      if (!ws.is_core[static_cast<size_t>(k)]) continue;
      for (int32_t j = ws.first_core[o2]; j < ws.occupied_start[o2 + 1]; ++j) {
        if (ws.is_core[static_cast<size_t>(j)] && Distance2(ws, k, j) <= eps2) {
          Union(ws.parent, k, j);
          root = Find(ws.parent, ws.first_core[o]);
          return;
        }
      }
    }
  };
  const auto join_points = [&](size_t o, size_t o2) {
    const bool same = o2 == o;
    for (int32_t k = ws.occupied_start[o]; k < ws.occupied_start[o + 1]; ++k) {
      if (!ws.is_core[static_cast<size_t>(k)]) continue;
      for (int32_t j = same ? k + 1 : ws.occupied_start[o2]; j < ws.occupied_start[o2 + 1]; ++j) {
        if (ws.is_core[static_cast<size_t>(j)] && Distance2(ws, k, j) <= eps2) {
          Union(ws.parent, k, j);
        }
      }
    }
  };
  for (size_t o = 0; o < occupied; ++o) {
    if (ws.first_core[o] < 0) continue;
    int32_t root = grid.dense_cells_are_cliques ? Find(ws.parent, ws.first_core[o]) : -1;
    ForListedNeighbours(ws, o, [&](size_t o2) {
      // Each pair of cells once (from the lower index); a clique cell's own core points are
      // one set already.
      if (o2 < o || ws.first_core[o2] < 0) return false;
      if (!grid.dense_cells_are_cliques) {
        join_points(o, o2);
      } else if (o2 != o) {
        join_cliques(o, o2, root);
      }
      return false;
    });
  }

  // 3. Labels in input order: clusters numbered by their lowest-index core point; a border
  //    point joins the cluster of its first core neighbour (cell order, then sorted order).
  auto& root_label = ws.sorted_labels;  // by sorted position of the root
  root_label.assign(static_cast<size_t>(n), kNoise);
  int32_t cluster = 0;
  for (int32_t i = 0; i < n; ++i) {
    const int32_t k = ws.sorted_of_point[static_cast<size_t>(i)];
    if (!ws.is_core[static_cast<size_t>(k)]) continue;
    int32_t& label = root_label[static_cast<size_t>(Find(ws.parent, k))];
    if (label == kNoise) label = cluster++;
    clusters.labels[static_cast<size_t>(i)] = label;
  }
  // Border points, in parallel: each reads the (now flattened) union-find and writes only its
  // own label.
  for (int32_t k = 0; k < n; ++k) ws.parent[static_cast<size_t>(k)] = Find(ws.parent, k);
  ForEachChunk(static_cast<size_t>(n), kPointChunk, [&](size_t, size_t first, size_t last) {
    for (auto i = static_cast<int32_t>(first); i < static_cast<int32_t>(last); ++i) {
      const int32_t k = ws.sorted_of_point[static_cast<size_t>(i)];
      if (ws.is_core[static_cast<size_t>(k)]) continue;
      ForListedNeighbours(
          ws, static_cast<size_t>(ws.occupied_of_sorted[static_cast<size_t>(k)]), [&](size_t o2) {
            for (int32_t j = ws.occupied_start[o2]; j < ws.occupied_start[o2 + 1]; ++j) {
              if (ws.is_core[static_cast<size_t>(j)] && Distance2(ws, k, j) <= eps2) {
                clusters.labels[static_cast<size_t>(i)] =
                    root_label[static_cast<size_t>(ws.parent[static_cast<size_t>(j)])];
                return true;
              }
            }
            return false;
          });
    }
  });

  GroupByLabel(cluster, ws.queue, clusters);
}

}  // namespace jointsim::perception

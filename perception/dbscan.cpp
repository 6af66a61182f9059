#include "perception/dbscan.h"

#include <algorithm>
#include <cmath>

namespace jointsim::perception {

namespace {

constexpr int32_t kUnvisited = -2;

struct Grid {
  float x0 = 0.0f, y0 = 0.0f, inv_cell = 1.0f;
  int nx = 1, ny = 1;
  int CellX(float x) const { return std::clamp(static_cast<int>((x - x0) * inv_cell), 0, nx - 1); }
  int CellY(float y) const { return std::clamp(static_cast<int>((y - y0) * inv_cell), 0, ny - 1); }
};

// Counting sort of the points into BEV cells of at least eps / 2, row-major (y, then x), with
// the coordinates copied into cell order.
Grid BuildGrid(const Points3f& points, const DbscanConfig& config, DbscanWorkspace& ws) {
  Grid grid;
  float x_min = points[0].x(), x_max = x_min, y_min = points[0].y(), y_max = y_min;
  for (const Eigen::Vector3f& p : points) {
    x_min = std::min(x_min, p.x());
    x_max = std::max(x_max, p.x());
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  double cell = 0.5 * config.eps_m;  // two cells reach eps: 5 x 5 cells cover the disc tighter
  while (((x_max - x_min) / cell + 1.0) * ((y_max - y_min) / cell + 1.0) > config.max_grid_cells) {
    cell *= 2.0;
  }
  grid.x0 = x_min;
  grid.y0 = y_min;
  grid.inv_cell = static_cast<float>(1.0 / cell);
  grid.nx = static_cast<int>((x_max - x_min) / cell) + 1;
  grid.ny = static_cast<int>((y_max - y_min) / cell) + 1;

  const size_t n = points.size();
  const size_t cells = static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny);
  ws.cell_start.assign(cells + 1, 0);
  ws.cell_of_point.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const int c = grid.CellY(points[i].y()) * grid.nx + grid.CellX(points[i].x());
    ws.cell_of_point[i] = c;
    ++ws.cell_start[static_cast<size_t>(c) + 1];
  }
  for (size_t c = 0; c < cells; ++c) ws.cell_start[c + 1] += ws.cell_start[c];
  ws.cell_points.resize(n);
  ws.sorted_of_point.resize(n);
  ws.xs.resize(n);
  ws.ys.resize(n);
  ws.zs.resize(n);
  ws.queue.assign(ws.cell_start.begin(), ws.cell_start.end() - 1);  // fill cursors
  for (size_t i = 0; i < n; ++i) {
    const auto c = static_cast<size_t>(ws.cell_of_point[i]);
    const auto k = static_cast<size_t>(ws.queue[c]++);
    ws.cell_points[k] = static_cast<int32_t>(i);
    ws.sorted_of_point[i] = static_cast<int32_t>(k);
    ws.xs[k] = points[i].x();
    ws.ys[k] = points[i].y();
    ws.zs[k] = config.use_z ? points[i].z() : 0.0f;
  }
  return grid;
}

// Sorted positions of all points within eps of sorted point k (k included). The cells x-2..x+2
// of one row are adjacent in cell order, so each of the 5 rows is one contiguous range.
void RegionQuery(const Grid& grid, const DbscanWorkspace& ws, int32_t k, float eps2,
                 std::vector<int32_t>& out) {
  out.clear();
  const auto ks = static_cast<size_t>(k);
  const float px = ws.xs[ks], py = ws.ys[ks], pz = ws.zs[ks];
  const int cx = grid.CellX(px), cy = grid.CellY(py);
  const int x_lo = std::max(0, cx - 2), x_hi = std::min(grid.nx - 1, cx + 2);
  for (int y = std::max(0, cy - 2); y <= std::min(grid.ny - 1, cy + 2); ++y) {
    const int32_t begin = ws.cell_start[static_cast<size_t>(y * grid.nx + x_lo)];
    const int32_t end = ws.cell_start[static_cast<size_t>(y * grid.nx + x_hi) + 1];
    for (int32_t j = begin; j < end; ++j) {
      const auto js = static_cast<size_t>(j);
      const float dx = ws.xs[js] - px, dy = ws.ys[js] - py, dz = ws.zs[js] - pz;
      if (dx * dx + dy * dy + dz * dz <= eps2) out.push_back(j);
    }
  }
}

}  // namespace

void Dbscan(const Points3f& points, const DbscanConfig& config, DbscanWorkspace& ws,
            Clusters& clusters) {
  clusters.labels.assign(points.size(), kNoise);
  clusters.offsets.assign(1, 0);
  clusters.indices.clear();
  if (points.empty()) return;
  const Grid grid = BuildGrid(points, config, ws);
  const auto eps2 = static_cast<float>(config.eps_m * config.eps_m);
  const auto min_points = static_cast<size_t>(config.min_points);
  auto& labels = ws.sorted_labels;  // indexed by sorted position
  labels.assign(points.size(), kUnvisited);
  int32_t cluster = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // seeds in input order
    const int32_t seed = ws.sorted_of_point[i];
    if (labels[static_cast<size_t>(seed)] != kUnvisited) continue;
    RegionQuery(grid, ws, seed, eps2, ws.neighbours);
    if (ws.neighbours.size() < min_points) {
      labels[static_cast<size_t>(seed)] = kNoise;  // may become a border point later
      continue;
    }
    // Expand breadth-first. A point is labelled when queued, so it is queued once; noise
    // points were queried already and are not core, so they only join as border points.
    labels[static_cast<size_t>(seed)] = cluster;
    ws.queue.clear();
    ws.queue.push_back(seed);
    for (size_t head = 0; head < ws.queue.size(); ++head) {
      const int32_t q = ws.queue[head];
      if (head > 0) {
        RegionQuery(grid, ws, q, eps2, ws.neighbours);
        if (ws.neighbours.size() < min_points) continue;  // border point
      }
      for (const int32_t j : ws.neighbours) {
        int32_t& label = labels[static_cast<size_t>(j)];
        if (label == kNoise) {
          label = cluster;
        } else if (label == kUnvisited) {
          label = cluster;
          ws.queue.push_back(j);
        }
      }
    }
    ++cluster;
  }

  // Labels back to input order, then indices grouped by cluster (a counting sort keeps the
  // ascending input order within each cluster).
  ws.cluster_count.assign(static_cast<size_t>(cluster) + 1, 0);
  for (size_t i = 0; i < points.size(); ++i) {
    const int32_t label = labels[static_cast<size_t>(ws.sorted_of_point[i])];
    clusters.labels[i] = label;
    if (label >= 0) ++ws.cluster_count[static_cast<size_t>(label) + 1];
  }
  clusters.offsets.resize(static_cast<size_t>(cluster) + 1);
  for (int32_t c = 0; c < cluster; ++c) {
    clusters.offsets[static_cast<size_t>(c) + 1] =
        clusters.offsets[static_cast<size_t>(c)] + ws.cluster_count[static_cast<size_t>(c) + 1];
  }
  clusters.indices.resize(static_cast<size_t>(clusters.offsets.back()));
  ws.queue.assign(clusters.offsets.begin(), clusters.offsets.end() - 1);
  for (size_t i = 0; i < points.size(); ++i) {
    const int32_t label = clusters.labels[i];
    if (label < 0) continue;
    clusters.indices[static_cast<size_t>(ws.queue[static_cast<size_t>(label)]++)] =
        static_cast<int32_t>(i);
  }
}

}  // namespace jointsim::perception

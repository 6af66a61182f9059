#include "perception/weather_filter.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "perception/parallel.h"

namespace jointsim::perception {
namespace {

constexpr size_t kChunk = 4096;  ///< points per parallel chunk (never the thread count)

constexpr int64_t kMaxCells = int64_t{1} << 22;

// A uniform grid whose cell is at least the largest search radius, so a point's neighbours lie
// in its own and the 26 adjacent cells; the points of its outer layer of cells are left out, so
// that every point in it has all 26 (no bounds to test). Which cell a point falls in
// only has to keep that property (the queries' answer does not depend on the cells), so the
// index is taken with a multiplication by the inverse side, and the side is a little over the
// radius so that no rounding can put a pair at the radius two cells apart.
struct Grid {
  double x0 = 0.0, y0 = 0.0, z0 = 0.0, cell = 1.0, inv_cell = 1.0;
  int nx = 0, ny = 0, nz = 0;
  std::array<int32_t, 27> around{};  ///< the offsets of a cell's 27 cells (itself included)
  /// The point's cell, or -1 when it lies in the outer layer or beyond (NaN: beyond).
  int32_t Cell(const core::CloudPoint& p) const {
    const double u = (p.x_m - x0) * inv_cell, v = (p.y_m - y0) * inv_cell,
                 w = (p.z_m - z0) * inv_cell;
    if (!(u >= 1.0 && u < nx - 1 && v >= 1.0 && v < ny - 1 && w >= 1.0 && w < nz - 1)) return -1;
    return (static_cast<int32_t>(w) * ny + static_cast<int32_t>(v)) * nx + static_cast<int32_t>(u);
  }
};

// Makes room for n items with a quarter to spare, so that a frame a little larger than any
// before does not move a buffer to fresh memory: the first touches of fresh pages (page
// faults) cost 2-3 ms a megabyte on these machines.
template <typename T>
void Room(std::vector<T>& v, size_t n) {
  if (v.capacity() < n) v.reserve(n + n / 4);
}

double HorizontalRange(const core::CloudPoint& p, const Eigen::Vector2d& sensor) {
  const double dx = p.x_m - sensor.x(), dy = p.y_m - sensor.y();
  return std::sqrt(dx * dx + dy * dy);  // not std::hypot: a third of the filter's time
}

double Radius(double range_m, const WeatherFilterConfig& c) {
  return std::max(c.min_radius_m, c.radius_multiplier * range_m * c.azimuth_step_rad);
}

// The grid over the box around the candidates (near and dim points) grown by a cell on every
// side, and per point its cell, or -1 for points that are not near or outside that box (no
// candidate has them within its radius). Sized by the candidates, a clear frame with a few dim
// points near the ego builds a few cells, not a quarter of a million over the whole near region
// (with the buffers' page faults, that made one frame in fifty of the town01 clouds take 3-8 ms;
// bounding only the heights by the candidates' left those). The near points and the candidates'
// box are found in parallel over fixed chunks (the boxes combined in chunk order); the counting
// sort runs in input order.
Grid BuildGrid(const core::PointCloud& in, const WeatherFilterConfig& c,
               WeatherFilterWorkspace& ws) {
  Grid g;
  const size_t chunks = (in.size() + kChunk - 1) / kChunk;
  std::vector<Eigen::AlignedBox3f> candidates(chunks);
  Room(ws.cell_of, in.size());
  ws.cell_of.resize(in.size());
  ForEachChunk(in.size(), kChunk, [&](size_t chunk, size_t begin, size_t end) {
    Eigen::AlignedBox3f box;
    for (size_t i = begin; i < end; ++i) {
      const core::CloudPoint& p = in[i];
      const bool near = HorizontalRange(p, c.sensor_xy_ego) < c.max_range_m;
      ws.cell_of[i] = near ? 0 : -1;
      if (near && p.intensity < c.max_intensity) box.extend(Eigen::Vector3f(p.x_m, p.y_m, p.z_m));
    }
    candidates[chunk] = box;
  });
  Eigen::AlignedBox3d box;
  for (const Eigen::AlignedBox3f& part : candidates)
    if (!part.isEmpty()) box.extend(part.cast<double>());
  g.cell = Radius(c.max_range_m, c) * (1.0 + 1e-6);
  for (;;) {  // grow the cells until the grid fits (still exact: the radius stays below a cell)
    const Eigen::Vector3d cells = box.sizes() / g.cell;
    g.nx = static_cast<int>(cells.x()) + 6;
    g.ny = static_cast<int>(cells.y()) + 6;
    g.nz = static_cast<int>(cells.z()) + 6;
    if (int64_t{g.nx} * g.ny * g.nz <= kMaxCells) break;
    g.cell *= 1.5;
  }
  g.inv_cell = 1.0 / g.cell;
  // The candidates' box, grown by a cell, lies in cells 1 .. n - 2 along each axis (all 27
  // around them exist); a near point outside those cells is no candidate's neighbour.
  g.x0 = box.min().x() - 2.5 * g.cell;
  g.y0 = box.min().y() - 2.5 * g.cell;
  g.z0 = box.min().z() - 2.5 * g.cell;
  size_t a = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) g.around[a++] = (dz * g.ny + dy) * g.nx + dx;
  ForEachChunk(in.size(), kChunk, [&](size_t, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
      if (ws.cell_of[i] == 0) ws.cell_of[i] = g.Cell(in[i]);
  });
  const size_t cells = static_cast<size_t>(g.nx) * static_cast<size_t>(g.ny * g.nz);
  Room(ws.cell_start, cells + 1);
  Room(ws.cursor, cells);
  ws.cell_start.assign(cells + 1, 0);
  for (const int32_t cell : ws.cell_of)
    if (cell >= 0) ++ws.cell_start[static_cast<size_t>(cell) + 1];
  for (size_t k = 1; k <= cells; ++k) ws.cell_start[k] += ws.cell_start[k - 1];
  Room(ws.cell_points, static_cast<size_t>(ws.cell_start[cells]));
  ws.cell_points.resize(static_cast<size_t>(ws.cell_start[cells]));
  ws.cursor.assign(ws.cell_start.begin(), ws.cell_start.end() - 1);
  if (c.require_bright_neighbour) {
    Room(ws.cell_bright, cells);
    Room(ws.bright_around, cells);
    ws.cell_bright.assign(cells, 0);
    ws.bright_around.assign(cells, 0);
    ws.bright_cells.clear();
  }
  for (size_t i = 0; i < in.size(); ++i) {
    if (ws.cell_of[i] < 0) continue;
    const auto cell = static_cast<size_t>(ws.cell_of[i]);
    ws.cell_points[static_cast<size_t>(ws.cursor[cell]++)] = static_cast<int32_t>(i);
    if (c.require_bright_neighbour && in[i].intensity >= c.max_intensity && !ws.cell_bright[cell]) {
      ws.cell_bright[cell] = 1;
      ws.bright_cells.push_back(static_cast<int32_t>(cell));
    }
  }
  // Every cell that has a bright point among its 27 (most queries end on this one flag).
  for (const int32_t cell : ws.bright_cells)
    for (const int32_t offset : g.around) ws.bright_around[static_cast<size_t>(cell + offset)] = 1;
  return g;
}

// Whether point i has at least min_neighbours other points within its dynamic radius (and,
// with require_bright_neighbour, a bright one among them: the answer does not depend on the
// order the cells are visited in).
bool HasNeighbours(const core::PointCloud& in, size_t i, const Grid& g,
                   const WeatherFilterConfig& c, const WeatherFilterWorkspace& ws) {
  const int32_t cell = ws.cell_of[i];
  // No bright point in the 27 cells around the point's: none within the radius either.
  if (c.require_bright_neighbour && !ws.bright_around[static_cast<size_t>(cell)]) return false;
  const core::CloudPoint& p = in[i];
  const double r = Radius(HorizontalRange(p, c.sensor_xy_ego), c);
  const double r2 = r * r;
  // The 27 cells around the point's: the radius is below a cell.
  int found = 0;
  bool bright = !c.require_bright_neighbour;
  for (const int32_t offset : g.around) {
    const auto k = static_cast<size_t>(cell + offset);
    // Enough neighbours already: only a bright one can still change the answer.
    if (c.require_bright_neighbour && found >= c.min_neighbours && !ws.cell_bright[k]) continue;
    for (int32_t j = ws.cell_start[k]; j < ws.cell_start[k + 1]; ++j) {
      const auto q = static_cast<size_t>(ws.cell_points[static_cast<size_t>(j)]);
      if (q == i) continue;
      const double ddx = in[q].x_m - p.x_m, ddy = in[q].y_m - p.y_m, ddz = in[q].z_m - p.z_m;
      if (ddx * ddx + ddy * ddy + ddz * ddz > r2) continue;
      bright = bright || in[q].intensity >= c.max_intensity;
      if (++found >= c.min_neighbours && bright) return true;
    }
  }
  return false;
}

}  // namespace

size_t FilterWeather(const core::PointCloud& in_ego, const WeatherFilterConfig& config,
                     WeatherFilterWorkspace& workspace, core::PointCloud& out_ego,
                     std::vector<int32_t>& removed) {
  removed.clear();
  out_ego.clear();
  bool any_candidate = false;
  for (const core::CloudPoint& p : in_ego) {
    any_candidate =
        any_candidate || (p.intensity < config.max_intensity &&
                          HorizontalRange(p, config.sensor_xy_ego) < config.max_range_m);
  }
  if (!config.enabled || !any_candidate) return 0;
  const Grid grid = BuildGrid(in_ego, config, workspace);
  // The neighbour queries in parallel over fixed chunks (each point's flag its own, each
  // chunk's count), then the split in input order (clear frames with no outlier copy nothing).
  Room(workspace.outlier, in_ego.size());
  workspace.outlier.resize(in_ego.size());
  std::vector<size_t> outliers((in_ego.size() + kChunk - 1) / kChunk, 0);
  ForEachChunk(in_ego.size(), kChunk, [&](size_t chunk, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const bool candidate =
          workspace.cell_of[i] >= 0 && in_ego[i].intensity < config.max_intensity;
      workspace.outlier[i] =
          candidate && !HasNeighbours(in_ego, i, grid, config, workspace) ? 1 : 0;
      outliers[chunk] += workspace.outlier[i];
    }
  });
  if (std::all_of(outliers.begin(), outliers.end(), [](size_t n) { return n == 0; })) return 0;
  Room(out_ego, in_ego.size());
  Room(removed, in_ego.size());
  for (size_t i = 0; i < in_ego.size(); ++i) {
    if (workspace.outlier[i]) {
      removed.push_back(static_cast<int32_t>(i));
    } else {
      out_ego.push_back(in_ego[i]);
    }
  }
  return removed.size();
}

}  // namespace jointsim::perception

#include "perception/hungarian.h"

#include <cstddef>
#include <limits>

namespace jointsim::perception {

using std::size_t;

namespace {

// Assigns every row of an n x m matrix (n <= m) to a distinct column; a[i*m + j], 0-based.
void SolveRowsLeqCols(const double* a, int n, int m, HungarianWorkspace& ws,
                      std::vector<int>& row_to_col) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto n1 = static_cast<size_t>(n) + 1, m1 = static_cast<size_t>(m) + 1;
  ws.u.assign(n1, 0.0);
  ws.v.assign(m1, 0.0);
  ws.match_col.assign(m1, 0);  // row (1-based) matched to column j; 0 = none
  ws.way.assign(m1, 0);
  for (int i = 1; i <= n; ++i) {
    ws.match_col[0] = i;
    int j0 = 0;
    ws.min_to.assign(m1, kInf);
    ws.used.assign(m1, 0);
    do {  // grow the alternating tree by Dijkstra on reduced costs
      ws.used[static_cast<size_t>(j0)] = 1;
      const int i0 = ws.match_col[static_cast<size_t>(j0)];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        const auto js = static_cast<size_t>(j);
        if (ws.used[js]) continue;
        const double reduced = a[static_cast<size_t>(i0 - 1) * static_cast<size_t>(m) + js - 1] -
                               ws.u[static_cast<size_t>(i0)] - ws.v[js];
        if (reduced < ws.min_to[js]) {
          ws.min_to[js] = reduced;
          ws.way[js] = j0;
        }
        if (ws.min_to[js] < delta) {
          delta = ws.min_to[js];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        const auto js = static_cast<size_t>(j);
        if (ws.used[js]) {
          ws.u[static_cast<size_t>(ws.match_col[js])] += delta;
          ws.v[js] -= delta;
        } else {
          ws.min_to[js] -= delta;
        }
      }
      j0 = j1;
    } while (ws.match_col[static_cast<size_t>(j0)] != 0);
    do {  // augment along the path
      const int j1 = ws.way[static_cast<size_t>(j0)];
      ws.match_col[static_cast<size_t>(j0)] = ws.match_col[static_cast<size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  row_to_col.assign(static_cast<size_t>(n), -1);
  for (int j = 1; j <= m; ++j) {
    const int i = ws.match_col[static_cast<size_t>(j)];
    if (i > 0) row_to_col[static_cast<size_t>(i - 1)] = j - 1;
  }
}

}  // namespace

void SolveAssignment(const std::vector<double>& cost, int rows, int cols, double forbidden_cost,
                     HungarianWorkspace& ws, std::vector<int>& row_to_col) {
  row_to_col.assign(static_cast<size_t>(rows), -1);
  if (rows == 0 || cols == 0) return;
  if (rows <= cols) {
    SolveRowsLeqCols(cost.data(), rows, cols, ws, row_to_col);
  } else {  // solve the transpose: columns choose rows
    ws.transposed.resize(cost.size());
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        ws.transposed[static_cast<size_t>(j) * static_cast<size_t>(rows) + static_cast<size_t>(i)] =
            cost[static_cast<size_t>(i) * static_cast<size_t>(cols) + static_cast<size_t>(j)];
      }
    }
    SolveRowsLeqCols(ws.transposed.data(), cols, rows, ws, ws.col_to_row);
    for (int j = 0; j < cols; ++j) {
      const int i = ws.col_to_row[static_cast<size_t>(j)];
      if (i >= 0) row_to_col[static_cast<size_t>(i)] = j;
    }
  }
  for (int i = 0; i < rows; ++i) {
    const int j = row_to_col[static_cast<size_t>(i)];
    if (j >= 0 &&
        cost[static_cast<size_t>(i) * static_cast<size_t>(cols) + static_cast<size_t>(j)] >=
            forbidden_cost) {
      row_to_col[static_cast<size_t>(i)] = -1;
    }
  }
}

}  // namespace jointsim::perception

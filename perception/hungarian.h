#pragma once
// Optimal assignment (Kuhn-Munkres, the shortest-augmenting-path form in O(n^2 m)) for the
// global nearest neighbour association of tracks and detections (paper, "UKF-GNN Framework").

#include <vector>

namespace jointsim::perception {

/// Buffers kept by the caller between frames.
struct HungarianWorkspace {
  std::vector<double> u, v, min_to;
  std::vector<int> match_col, way, col_to_row;
  std::vector<char> used;
  std::vector<double> transposed;
};

/// Minimum-cost assignment on a rows x cols cost matrix (row-major). Fills row_to_col with a
/// column per row, or -1 where a row stays unassigned (rows > cols) or where the cost of the
/// chosen pair is at least `forbidden_cost` (gated out). Ties break towards lower indices.
void SolveAssignment(const std::vector<double>& cost, int rows, int cols, double forbidden_cost,
                     HungarianWorkspace& workspace, std::vector<int>& row_to_col);

}  // namespace jointsim::perception

// Optimal assignment (perception/hungarian.h) against brute force.

#include "perception/hungarian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "core/random.h"

namespace jointsim::perception {
namespace {

double BruteForceBest(const std::vector<double>& cost, int rows, int cols) {
  // Every injective map of min(rows, cols) elements (rows <= cols here).
  std::vector<int> perm(static_cast<size_t>(cols));
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do {
    double sum = 0.0;
    for (int i = 0; i < rows; ++i)
      sum += cost[static_cast<size_t>(i * cols + perm[static_cast<size_t>(i)])];
    best = std::min(best, sum);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Hungarian, KnownThreeByThree) {
  const std::vector<double> cost = {4, 1, 3,  //
                                    2, 0, 5,  //
                                    3, 2, 2};
  HungarianWorkspace ws;
  std::vector<int> match;
  SolveAssignment(cost, 3, 3, 1e9, ws, match);
  EXPECT_EQ(match, (std::vector<int>{1, 0, 2}));  // 1 + 2 + 2 = 5
}

TEST(Hungarian, MatchesBruteForceOnRandomRectangularMatrices) {
  const core::CounterRng rng(3, core::RandomPurpose::kPerception, 5);
  uint64_t k = 0;
  HungarianWorkspace ws;
  for (int trial = 0; trial < 60; ++trial) {
    const int rows = 1 + static_cast<int>(rng.Below(k++, 6));
    const int cols = 1 + static_cast<int>(rng.Below(k++, 6));
    std::vector<double> cost(static_cast<size_t>(rows * cols));
    for (double& c : cost) c = rng.Uniform(k++, 0.0, 10.0);
    std::vector<int> match;
    SolveAssignment(cost, rows, cols, 1e9, ws, match);
    double sum = 0.0;
    std::vector<int> used(static_cast<size_t>(cols), 0);
    int assigned = 0;
    for (int i = 0; i < rows; ++i) {
      const int j = match[static_cast<size_t>(i)];
      if (j < 0) continue;
      ASSERT_EQ(used[static_cast<size_t>(j)]++, 0);
      sum += cost[static_cast<size_t>(i * cols + j)];
      ++assigned;
    }
    EXPECT_EQ(assigned, std::min(rows, cols));
    // Brute force over the smaller side.
    std::vector<double> t(cost.size());
    int r = rows, c = cols;
    if (rows > cols) {
      for (int i = 0; i < rows; ++i) {
        for (int j = 0; j < cols; ++j)
          t[static_cast<size_t>(j * rows + i)] = cost[static_cast<size_t>(i * cols + j)];
      }
      std::swap(r, c);
    } else {
      t = cost;
    }
    EXPECT_NEAR(sum, BruteForceBest(t, r, c), 1e-9) << "trial " << trial;
  }
}

TEST(Hungarian, GatedPairsStayUnassigned) {
  const double kOff = 1e9;
  const std::vector<double> cost = {0.5, kOff,  //
                                    kOff, kOff};
  HungarianWorkspace ws;
  std::vector<int> match;
  SolveAssignment(cost, 2, 2, kOff, ws, match);
  EXPECT_EQ(match, (std::vector<int>{0, -1}));
}

}  // namespace
}  // namespace jointsim::perception

// The assignment solver (core/assignment.h) against brute force and known optima.
#include "core/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

namespace vw::core {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();  // no forbidden entries

// The cheapest assignment of every row (rows ≤ cols) by trying every permutation.
double brute_force(const std::vector<double>& cost, int rows, int cols) {
  std::vector<int> perm(static_cast<std::size_t>(cols));
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do {
    double sum = 0;
    for (int r = 0; r < rows; ++r)
      sum += cost[static_cast<std::size_t>(r * cols + perm[static_cast<std::size_t>(r)])];
    best = std::min(best, sum);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

double cost_of(const std::vector<double>& cost, int cols, const std::vector<int>& col_of_row) {
  double sum = 0;
  for (std::size_t r = 0; r < col_of_row.size(); ++r) {
    if (col_of_row[r] >= 0)
      sum += cost[r * static_cast<std::size_t>(cols) + static_cast<std::size_t>(col_of_row[r])];
  }
  return sum;
}

TEST(Assignment, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 10.0);
  for (const auto& [rows, cols] :
       {std::pair{1, 1}, {3, 3}, {5, 5}, {3, 6}, {6, 3}, {7, 7}, {2, 7}}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> cost(static_cast<std::size_t>(rows * cols));
      for (double& c : cost) c = std::round(u(rng) * 10) / 10;
      const std::vector<int> got = solve_assignment(cost, rows, cols, kNone);
      ASSERT_EQ(got.size(), static_cast<std::size_t>(rows));
      // Distinct columns, and as many assigned as the smaller side.
      std::vector<int> used;
      for (int c : got) {
        if (c >= 0) used.push_back(c);
      }
      std::sort(used.begin(), used.end());
      EXPECT_EQ(std::unique(used.begin(), used.end()), used.end());
      EXPECT_EQ(used.size(), static_cast<std::size_t>(std::min(rows, cols)));
      // rows > cols: compare against the transposed brute force.
      double expected = 0;
      if (rows <= cols) {
        expected = brute_force(cost, rows, cols);
      } else {
        std::vector<double> t(cost.size());
        for (int r = 0; r < rows; ++r)
          for (int c = 0; c < cols; ++c)
            t[static_cast<std::size_t>(c * rows + r)] =
                cost[static_cast<std::size_t>(r * cols + c)];
        expected = brute_force(t, cols, rows);
      }
      EXPECT_NEAR(cost_of(cost, cols, got), expected, 1e-9) << rows << "x" << cols << " #" << trial;
    }
  }
}

TEST(Assignment, PrefersTheCrossingFreeAssignmentOverGreedy) {
  // Greedy would take the 1.0 pair and leave 10 + 10; the optimum is 2 + 2.
  const std::vector<double> cost = {1.0, 2.0, 2.0, 10.0};
  const std::vector<int> got = solve_assignment(cost, 2, 2, kNone);
  EXPECT_EQ(got[0], 1);
  EXPECT_EQ(got[1], 0);
}

TEST(Assignment, KnownOptimaSquareAndRectangular) {
  // Greedy takes row 0 → column 0 (1) and then pays 100 for row 1; the optimum gives row 1
  // its only cheap column: 0 → 1 (2), 1 → 0 (3), 2 → 2 (5) = 10 (next best 105).
  const std::vector<double> c = {1, 2, 100, 3, 100, 100, 100, 4, 5};
  EXPECT_EQ(solve_assignment(c, 3, 3, 1e9), (std::vector<int>{1, 0, 2}));
  // Forbidden entries are never chosen: row 1 gets nothing.
  const std::vector<double> f = {1, 1e9, 1e9, 1e9};
  EXPECT_EQ(solve_assignment(f, 2, 2, 1e9), (std::vector<int>{0, -1}));
  // More rows than columns, and more columns than rows.
  const std::vector<double> tall = {5, 1, 2, 9, 1, 7};  // 3 × 2
  EXPECT_EQ(solve_assignment(tall, 3, 2, 1e9), (std::vector<int>{1, -1, 0}));
  const std::vector<double> wide = {5, 2, 1, 9, 1, 7};  // 2 × 3
  EXPECT_EQ(solve_assignment(wide, 2, 3, 1e9), (std::vector<int>{2, 1}));
}

}  // namespace
}  // namespace vw::core

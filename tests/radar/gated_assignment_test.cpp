// The gated assignment solved group by group against core::solve_assignment of the whole
// matrix (rows × (columns + one "none" column per row)): the same column for every row, bit
// for bit, on random sparse problems with continuous costs, with integer costs (many ties), and
// with rows and columns that have no pair at all.
#include "radar/gated_assignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/assignment.h"
#include "core/random_stream.h"

using namespace vw::radar;

namespace {

struct Problem {
  int rows = 0, columns = 0;
  std::vector<GatedPair> pairs;
  std::vector<double> none_cost;
};

// Rows and columns scattered on a line; a pair is allowed when they are close (as a gate), so
// the problem falls apart into groups of various sizes.
Problem random_problem(vw::core::RandomStream& rs, int rows, int columns, double gate,
                       bool integer_costs) {
  Problem p;
  p.rows = rows;
  p.columns = columns;
  std::vector<double> row_at, column_at;
  for (int i = 0; i < rows; ++i) row_at.push_back(rs.uniform(0, 100));
  for (int j = 0; j < columns; ++j) column_at.push_back(rs.uniform(0, 100));
  for (int i = 0; i < rows; ++i) {
    double none = 3.0;
    for (int j = 0; j < columns; ++j) {
      const double d =
          std::fabs(row_at[static_cast<std::size_t>(i)] - column_at[static_cast<std::size_t>(j)]);
      if (d > gate) continue;
      double c = d * d + rs.uniform(-2, 2);  // may be negative, as d² + ln|S|
      if (integer_costs) c = std::round(c);
      p.pairs.push_back({i, j, c});
      none = std::max(none, c + 1.0);
    }
    p.none_cost.push_back(none);
  }
  return p;
}

std::vector<int> whole_matrix(const Problem& p) {
  const double forbidden = 1e300;
  const int width = p.columns + p.rows;
  std::vector<double> cost(static_cast<std::size_t>(p.rows) * static_cast<std::size_t>(width),
                           forbidden);
  for (const GatedPair& e : p.pairs)
    cost[static_cast<std::size_t>(e.row * width + e.column)] = e.cost;
  for (int i = 0; i < p.rows; ++i)
    cost[static_cast<std::size_t>(i * width + p.columns + i)] =
        p.none_cost[static_cast<std::size_t>(i)];
  std::vector<int> column = vw::core::solve_assignment(cost, p.rows, width, forbidden);
  for (int& c : column)
    if (c >= p.columns) c = -1;
  return column;
}

}  // namespace

TEST(GatedAssignment, GroupByGroupEqualsTheWholeMatrix) {
  vw::core::RandomStream rs(17, "gated_assignment");
  GatedAssignment solver;  // reused: scratch kept between calls must not leak
  int assigned = 0, groups_with_contention = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = static_cast<int>(rs.uniform(0, 60)),
              columns = static_cast<int>(rs.uniform(0, 60));
    const double gate = rs.uniform(0.5, 6.0);
    const Problem p = random_problem(rs, rows, columns, gate, trial % 2 == 1);
    const std::vector<int> expected = whole_matrix(p);
    const std::vector<int>& got = solver.solve(p.rows, p.columns, p.pairs, p.none_cost);
    ASSERT_EQ(got, expected) << "trial " << trial << ", " << rows << " x " << columns;
    for (int c : got) assigned += c >= 0;
    groups_with_contention += static_cast<int>(p.pairs.size()) > rows;
  }
  // The problems were not trivial: many rows got a column, and rows competed for columns.
  EXPECT_GT(assigned, 1000);
  EXPECT_GT(groups_with_contention, 100);
}

TEST(GatedAssignment, RowsWithoutPairsGetNone) {
  GatedAssignment solver;
  const std::vector<GatedPair> pairs = {{1, 0, 2.0}};
  const std::vector<int>& got = solver.solve(3, 2, pairs, {5.0, 5.0, 5.0});
  EXPECT_EQ(got, (std::vector<int>{-1, 0, -1}));
  EXPECT_TRUE(solver.solve(0, 4, {}, {}).empty());
}

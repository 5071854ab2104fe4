#include "core/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vw::core {

namespace {

// Rows ≤ columns: every row is assigned. Shortest augmenting paths over reduced costs
// c(i, j) − u(i) − v(j) ≥ 0; column 0 is a virtual start.
std::vector<int> hungarian_rows_le_columns(const std::vector<double>& cost, int n, int m,
                                           bool transposed) {
  auto c = [&](int i, int j) {  // 1-based
    return transposed ? cost[static_cast<std::size_t>((j - 1) * n + (i - 1))]
                      : cost[static_cast<std::size_t>((i - 1) * m + (j - 1))];
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(n) + 1, 0), v(static_cast<std::size_t>(m) + 1, 0);
  std::vector<int> row_of(static_cast<std::size_t>(m) + 1, 0),
      way(static_cast<std::size_t>(m) + 1, 0);
  std::vector<double> min_to(static_cast<std::size_t>(m) + 1);
  std::vector<char> used(static_cast<std::size_t>(m) + 1);
  for (int i = 1; i <= n; ++i) {
    row_of[0] = i;
    int j0 = 0;
    std::fill(min_to.begin(), min_to.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = row_of[static_cast<std::size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double reduced =
            c(i0, j) - u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (reduced < min_to[static_cast<std::size_t>(j)]) {
          min_to[static_cast<std::size_t>(j)] = reduced;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (min_to[static_cast<std::size_t>(j)] < delta) {
          delta = min_to[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          u[static_cast<std::size_t>(row_of[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          min_to[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (row_of[static_cast<std::size_t>(j0)] != 0);
    do {  // flip the augmenting path
      const int j1 = way[static_cast<std::size_t>(j0)];
      row_of[static_cast<std::size_t>(j0)] = row_of[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column_of_row(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= m; ++j) {
    if (row_of[static_cast<std::size_t>(j)] != 0)
      column_of_row[static_cast<std::size_t>(row_of[static_cast<std::size_t>(j)] - 1)] = j - 1;
  }
  return column_of_row;
}

}  // namespace

std::vector<int> solve_assignment(const std::vector<double>& cost, int rows, int columns,
                                  double forbidden) {
  std::vector<int> result(static_cast<std::size_t>(rows), -1);
  if (rows == 0 || columns == 0) return result;
  // Forbidden entries get a cost larger than any sum of allowed ones, so the solver takes one
  // only when nothing else completes the assignment; such picks are then undone.
  double big = 1;
  for (double c : cost)
    if (c < forbidden) big += std::fabs(c);
  std::vector<double> capped(cost.size());
  for (std::size_t k = 0; k < cost.size(); ++k) capped[k] = cost[k] < forbidden ? cost[k] : big;
  if (rows <= columns) {
    result = hungarian_rows_le_columns(capped, rows, columns, false);
  } else {
    const std::vector<int> row_of_column = hungarian_rows_le_columns(capped, columns, rows, true);
    for (int j = 0; j < columns; ++j) {
      if (row_of_column[static_cast<std::size_t>(j)] >= 0)
        result[static_cast<std::size_t>(row_of_column[static_cast<std::size_t>(j)])] = j;
    }
  }
  for (int i = 0; i < rows; ++i) {
    const int j = result[static_cast<std::size_t>(i)];
    if (j >= 0 && cost[static_cast<std::size_t>(i * columns + j)] >= forbidden)
      result[static_cast<std::size_t>(i)] = -1;
  }
  return result;
}

}  // namespace vw::core

#include "score/hungarian.h"

#include <algorithm>
#include <limits>

namespace vw::score {
namespace {

// rows ≤ cols. u, v: dual potentials; way: the column before each column on the shortest path.
std::vector<int> assign_wide(const std::vector<double>& cost, int rows, int cols, bool transposed) {
  const double inf = std::numeric_limits<double>::infinity();
  auto c = [&](int r, int k) {
    return transposed ? cost[static_cast<std::size_t>(k) * static_cast<std::size_t>(rows) +
                             static_cast<std::size_t>(r)]
                      : cost[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                             static_cast<std::size_t>(k)];
  };
  const auto n = static_cast<std::size_t>(rows), m = static_cast<std::size_t>(cols);
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> row_of_col(m + 1, 0);  // 1-based rows, 0 = free; column 0 is the root
  std::vector<int> way(m + 1, 0);
  std::vector<double> min_to(m + 1);
  std::vector<char> used(m + 1);
  for (int r = 1; r <= rows; ++r) {
    row_of_col[0] = r;
    int col = 0;
    std::fill(min_to.begin(), min_to.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[static_cast<std::size_t>(col)] = 1;
      const int row = row_of_col[static_cast<std::size_t>(col)];
      double delta = inf;
      int next = 0;
      for (int k = 1; k <= cols; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        if (used[kk]) continue;
        const double reduced = c(row - 1, k - 1) - u[static_cast<std::size_t>(row)] - v[kk];
        if (reduced < min_to[kk]) {
          min_to[kk] = reduced;
          way[kk] = col;
        }
        if (min_to[kk] < delta) {
          delta = min_to[kk];
          next = k;
        }
      }
      for (std::size_t k = 0; k <= m; ++k) {
        if (used[k]) {
          u[static_cast<std::size_t>(row_of_col[k])] += delta;
          v[k] -= delta;
        } else {
          min_to[k] -= delta;
        }
      }
      col = next;
    } while (row_of_col[static_cast<std::size_t>(col)] != 0);
    do {  // flip the augmenting path
      const int prev = way[static_cast<std::size_t>(col)];
      row_of_col[static_cast<std::size_t>(col)] = row_of_col[static_cast<std::size_t>(prev)];
      col = prev;
    } while (col != 0);
  }
  std::vector<int> col_of_row(n, -1);
  for (std::size_t k = 1; k <= m; ++k) {
    if (row_of_col[k] > 0)
      col_of_row[static_cast<std::size_t>(row_of_col[k] - 1)] = static_cast<int>(k) - 1;
  }
  return col_of_row;
}

}  // namespace

std::vector<int> min_cost_assignment(const std::vector<double>& cost, int rows, int cols) {
  if (rows <= 0 || cols <= 0)
    return std::vector<int>(static_cast<std::size_t>(std::max(rows, 0)), -1);
  if (rows <= cols) return assign_wide(cost, rows, cols, false);
  // More rows than columns: assign the columns to rows, then invert.
  const std::vector<int> row_of_col = assign_wide(cost, cols, rows, true);
  std::vector<int> col_of_row(static_cast<std::size_t>(rows), -1);
  for (int k = 0; k < cols; ++k) {
    const int r = row_of_col[static_cast<std::size_t>(k)];
    if (r >= 0) col_of_row[static_cast<std::size_t>(r)] = k;
  }
  return col_of_row;
}

}  // namespace vw::score

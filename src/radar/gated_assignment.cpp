#include "radar/gated_assignment.h"

#include <algorithm>

#include "core/assignment.h"

namespace vw::radar {

namespace {

int find_root(std::vector<int>& parent, int a) {
  while (parent[static_cast<std::size_t>(a)] != a) {
    const int up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    parent[static_cast<std::size_t>(a)] = up;  // path halving
    a = up;
  }
  return a;
}

}  // namespace

const std::vector<int>& GatedAssignment::solve(int rows, int columns,
                                               const std::vector<GatedPair>& pairs,
                                               const std::vector<double>& none_cost) {
  const int n = rows, nodes = rows + columns;
  const auto at = [](int k) { return static_cast<std::size_t>(k); };
  result_.assign(at(n), -1);
  // Groups: rows and columns joined by the allowed pairs.
  parent_.resize(at(nodes));
  for (int k = 0; k < nodes; ++k) parent_[at(k)] = k;
  for (const GatedPair& e : pairs) {
    const int a = find_root(parent_, e.row), b = find_root(parent_, n + e.column);
    if (a != b) parent_[at(std::max(a, b))] = std::min(a, b);
  }
  group_of_.assign(at(nodes), -1);
  int groups = 0;
  for (int k = 0; k < nodes; ++k) {
    const auto r = at(find_root(parent_, k));
    if (group_of_[r] < 0) group_of_[r] = groups++;
    group_of_[at(k)] = group_of_[r];
  }
  // Each group's rows and columns in ascending order and its pairs: a counting sort by group.
  const auto ng = at(groups);
  row_begin_.assign(ng + 1, 0);
  column_begin_.assign(ng + 1, 0);
  pair_begin_.assign(ng + 1, 0);
  for (int k = 0; k < nodes; ++k) ++(k < n ? row_begin_ : column_begin_)[at(group_of_[at(k)]) + 1];
  for (const GatedPair& e : pairs) ++pair_begin_[at(group_of_[at(e.row)]) + 1];
  for (std::size_t g = 0; g < ng; ++g) {
    row_begin_[g + 1] += row_begin_[g];
    column_begin_[g + 1] += column_begin_[g];
    pair_begin_[g + 1] += pair_begin_[g];
  }
  members_.resize(at(nodes));  // rows, then columns
  local_.resize(at(nodes));    // the index of each within its group
  auto place = [&](int k0, int k1, const std::vector<int>& begin, int base) {
    fill_.assign(begin.begin(), begin.end() - 1);
    for (int k = k0; k < k1; ++k) {
      const auto g = at(group_of_[at(k)]);
      local_[at(k)] = fill_[g] - begin[g];
      members_[at(base + fill_[g]++)] = k - k0;
    }
  };
  place(0, n, row_begin_, 0);
  place(n, nodes, column_begin_, n);
  group_pairs_.resize(pairs.size());
  fill_.assign(pair_begin_.begin(), pair_begin_.end() - 1);
  for (std::size_t e = 0; e < pairs.size(); ++e)
    group_pairs_[at(fill_[at(group_of_[at(pairs[e].row)])]++)] = static_cast<int>(e);

  const double forbidden = 1e300;
  for (std::size_t g = 0; g < ng; ++g) {
    const int k = row_begin_[g + 1] - row_begin_[g], pc = column_begin_[g + 1] - column_begin_[g];
    if (k == 0 || pc == 0) continue;  // a lone column, or a row without pairs: none
    const int* group_rows = members_.data() + row_begin_[g];
    const int* group_columns = members_.data() + n + column_begin_[g];
    const int width = pc + k;  // its columns, then the rows' own "none" columns
    cost_.assign(at(k) * at(width), forbidden);
    for (int q = pair_begin_[g]; q < pair_begin_[g + 1]; ++q) {
      const GatedPair& e = pairs[at(group_pairs_[at(q)])];
      cost_[at(local_[at(e.row)] * width + local_[at(n + e.column)])] = e.cost;
    }
    for (int r = 0; r < k; ++r) cost_[at(r * width + pc + r)] = none_cost[at(group_rows[r])];
    const std::vector<int> sub = core::solve_assignment(cost_, k, width, forbidden);
    for (int r = 0; r < k; ++r) {
      const int c = sub[at(r)];
      if (c >= 0 && c < pc) result_[at(group_rows[r])] = group_columns[c];
    }
  }
  return result_;
}

}  // namespace vw::radar

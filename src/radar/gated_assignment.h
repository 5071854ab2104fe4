#pragma once
// The assignment of a gated tracker (GNN): rows (tracks) to columns (plots) where only gated
// pairs are allowed and each row has a column of its own for "none". The whole matrix,
// rows × (columns + rows), is what core::solve_assignment would be given; it is sparse, and
// rows and columns fall apart into groups that share no allowed pair. Each group is solved on
// its own rows and columns, kept in their order, which gives the assignment of the whole matrix
// at a fraction of its O(n²·(n + m)) cost: a row's search for an augmenting path never leaves
// its group (a forbidden pair costs more than any path inside it), and the rows of the other
// groups change neither the potentials nor the choices inside it
// (tests/radar/gated_assignment_test.cpp compares the two).
#include <vector>

namespace vw::radar {

struct GatedPair {
  int row = 0, column = 0;
  double cost = 0;
};

class GatedAssignment {
 public:
  // `pairs`: the allowed (row, column) pairs, each at most once, columns < `columns`;
  // `none_cost[r]`: row r's own "none" column. Returns for each row its column, or −1 for none.
  const std::vector<int>& solve(int rows, int columns, const std::vector<GatedPair>& pairs,
                                const std::vector<double>& none_cost);

 private:
  // Scratch kept between calls: union-find over rows (0…n−1) and columns (n…n+m−1), then each
  // group's members and pairs (CSR, ascending).
  std::vector<int> parent_, group_of_, members_, local_, group_pairs_, fill_;
  std::vector<int> row_begin_, column_begin_, pair_begin_;
  std::vector<double> cost_;  // one group's matrix
  std::vector<int> result_;
};

}  // namespace vw::radar

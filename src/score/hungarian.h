#pragma once
// Minimum-cost assignment (the Hungarian method, shortest augmenting paths with potentials,
// O(n²m)) on a dense rows × cols cost matrix with rows ≤ cols or not: every row of the smaller
// side is assigned to a distinct column of the larger.
#include <vector>

namespace vw::score {

// cost is row-major, rows × cols. Returns, per row, its column (−1 when rows > cols and the row
// was left over).
std::vector<int> min_cost_assignment(const std::vector<double>& cost, int rows, int cols);

}  // namespace vw::score

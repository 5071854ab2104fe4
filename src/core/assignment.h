#pragma once
// The assignment problem (rows to columns, least total cost), solved exactly by the Hungarian
// method with row and column potentials (Kuhn 1955, Munkres 1957), O(n²·m) for n ≤ m rows.
// Used by the radar tracker's global nearest neighbour association and by the scorer's
// truth-to-track matching.
#include <vector>

namespace vw::core {

// cost is rows × columns, row-major; entries ≥ `forbidden` may not be chosen. Returns for each
// row the column it gets, or −1 (a row whose every cheaper choice is taken, or only forbidden
// ones remain). Rectangular matrices of any shape.
std::vector<int> solve_assignment(const std::vector<double>& cost, int rows, int columns,
                                  double forbidden);

}  // namespace vw::core

#pragma once
// The pairs of vessels closer than a range, found through a grid of cells as wide as the range:
// built once (the vessels sorted by cell into one flat array, its buffers kept for the next
// step), then each vessel meets only the vessels of the 3 x 3 cells around its own, so the cost
// grows with the vessels and their neighbours, not with the square of the fleet.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vw::traffic {

class PairGrid {
 public:
  // Sorts the points (x_m[i], y_m[i]) into cells `range_m` wide; with `include` (one flag per
  // point) only the points flagged take part.
  void build(std::vector<double> x_m, std::vector<double> y_m, double range_m,
             const std::vector<char>* include = nullptr);

  // Calls f(i, j) once for every pair i < j closer than the range (by std::hypot, as before the
  // grid), in order of i, then of the cells around i (west to east, south to north), then of j.
  template <class F>
  void for_each_pair(F&& f) const {
    for (std::size_t i = 0; i < cell_of_.size(); ++i) {
      if (cell_of_[i] == kLeftOut) continue;
      const double xi = x_m_[i], yi = y_m_[i];
      const std::uint64_t column = cell_of_[i] >> 32, row = cell_of_[i] & 0xffffffffu;
      for (std::uint64_t c = column - 1; c <= column + 1; ++c) {
        // The three cells of a column are neighbours in the sorted array.
        const std::uint64_t first = (c << 32) | (row - 1), last = (c << 32) | (row + 1);
        auto it = std::lower_bound(sorted_.begin(), sorted_.end(), first,
                                   [](const Entry& e, std::uint64_t key) { return e.cell < key; });
        for (; it != sorted_.end() && it->cell <= last; ++it) {
          if (it->index <= i) continue;
          if (closer_than_range(it->x_m - xi, it->y_m - yi)) f(i, std::size_t{it->index});
        }
      }
    }
  }

 private:
  static constexpr std::uint64_t kLeftOut = ~std::uint64_t{0};
  struct Entry {
    std::uint64_t cell;
    std::uint32_t index;
    double x_m, y_m;
  };
  // hypot(dx, dy) < range: the squares decide unless they are within rounding of the range.
  bool closer_than_range(double dx_m, double dy_m) const {
    const double d2 = dx_m * dx_m + dy_m * dy_m;
    if (d2 < inner2_m2_) return true;
    if (d2 > outer2_m2_) return false;
    return std::hypot(dx_m, dy_m) < range_m_;
  }

  double range_m_ = 0.0;
  double inner2_m2_ = 0.0;  // (range (1 - 1e-9))^2
  double outer2_m2_ = 0.0;  // (range (1 + 1e-9))^2
  std::vector<double> x_m_, y_m_;
  std::vector<std::uint64_t> cell_of_;  // per point: column << 32 | row, or kLeftOut
  std::vector<Entry> sorted_;           // by cell, then index
};

}  // namespace vw::traffic

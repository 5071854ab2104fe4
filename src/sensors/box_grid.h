#pragma once
// Items (hulls, world segments) bucketed by their bounding boxes in a dense uniform grid:
// each cell is an index range into one array, built by counting (no hashing per cell, no
// allocation per cell). Area larger than ~4 M cells gets coarser cells.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vw::sensors {

struct Box {
  double x0_m = 0.0, y0_m = 0.0, x1_m = 0.0, y1_m = 0.0;
};

class BoxGrid {
 public:
  explicit BoxGrid(double cell_m = 100.0) : wanted_cell_m_(cell_m) {}
  // Replaces the contents with item k of boxes in every cell its box touches.
  void build(const std::vector<Box>& boxes);
  // Calls f(k) for every item whose cells meet [x0, x1] × [y0, y1]; an item may come
  // once per shared cell.
  template <class F>
  void for_each_near(double x0, double y0, double x1, double y1, F&& f) const {
    if (nx_ == 0) return;
    const auto i0 = std::max<std::int64_t>(cell(x0 - x0_m_), 0),
               i1 = std::min(cell(x1 - x0_m_), nx_ - 1);
    const auto j0 = std::max<std::int64_t>(cell(y0 - y0_m_), 0),
               j1 = std::min(cell(y1 - y0_m_), ny_ - 1);
    for (auto j = j0; j <= j1; ++j) {
      for (auto i = i0; i <= i1; ++i) {
        const auto c = static_cast<std::size_t>(j * nx_ + i);
        for (std::uint32_t n = start_[c]; n < start_[c + 1]; ++n) f(items_[n]);
      }
    }
  }

 private:
  std::int64_t cell(double offset_m) const {
    return static_cast<std::int64_t>(std::floor(offset_m / cell_m_));
  }
  double wanted_cell_m_;
  double cell_m_ = 100.0;
  double x0_m_ = 0.0, y0_m_ = 0.0;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // nx·ny + 1 offsets into items_
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> fill_;  // build(): next free slot per cell
};

}  // namespace vw::sensors

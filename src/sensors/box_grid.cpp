#include "sensors/box_grid.h"

namespace vw::sensors {

void BoxGrid::build(const std::vector<Box>& boxes) {
  nx_ = ny_ = 0;
  start_.assign(1, 0);
  items_.clear();
  if (boxes.empty()) return;
  Box all = boxes[0];
  for (const Box& b : boxes) {
    all.x0_m = std::min(all.x0_m, b.x0_m), all.x1_m = std::max(all.x1_m, b.x1_m);
    all.y0_m = std::min(all.y0_m, b.y0_m), all.y1_m = std::max(all.y1_m, b.y1_m);
  }
  cell_m_ = wanted_cell_m_;
  const double area = std::max(1.0, (all.x1_m - all.x0_m) * (all.y1_m - all.y0_m));
  if (area / (cell_m_ * cell_m_) > 4e6) cell_m_ = std::sqrt(area / 4e6);
  x0_m_ = all.x0_m;
  y0_m_ = all.y0_m;
  nx_ = cell(all.x1_m - x0_m_) + 1;
  ny_ = cell(all.y1_m - y0_m_) + 1;
  auto for_cells = [&](const Box& b, auto&& f) {
    const auto i0 = cell(b.x0_m - x0_m_), i1 = cell(b.x1_m - x0_m_);
    const auto j0 = cell(b.y0_m - y0_m_), j1 = cell(b.y1_m - y0_m_);
    for (auto j = j0; j <= j1; ++j) {
      for (auto i = i0; i <= i1; ++i) f(static_cast<std::size_t>(j * nx_ + i));
    }
  };
  start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
  for (const Box& b : boxes) for_cells(b, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::uint32_t k = 0; k < boxes.size(); ++k)
    for_cells(boxes[k], [&](std::size_t c) { items_[fill_[c]++] = k; });
}

}  // namespace vw::sensors

#include "traffic/pair_grid.h"

#include <utility>

namespace vw::traffic {

void PairGrid::build(std::vector<double> x_m, std::vector<double> y_m, double range_m,
                     const std::vector<char>* include) {
  range_m_ = range_m;
  inner2_m2_ = range_m * (1.0 - 1e-9) * range_m * (1.0 - 1e-9);
  outer2_m2_ = range_m * (1.0 + 1e-9) * range_m * (1.0 + 1e-9);
  x_m_ = std::move(x_m);
  y_m_ = std::move(y_m);
  // Cells as floor(v / range), shifted by 2^31 so that every column and row (and the ones
  // around it) is a non-negative 32-bit number.
  auto cell = [range_m](double v) {
    return static_cast<std::uint64_t>(static_cast<long long>(std::floor(v / range_m)) +
                                      (1LL << 31)) &
           0xffffffffu;
  };
  cell_of_.resize(x_m_.size());
  sorted_.clear();
  for (std::size_t i = 0; i < x_m_.size(); ++i) {
    if (include && !(*include)[i]) {
      cell_of_[i] = kLeftOut;
      continue;
    }
    cell_of_[i] = (cell(x_m_[i]) << 32) | cell(y_m_[i]);
    sorted_.push_back({cell_of_[i], static_cast<std::uint32_t>(i), x_m_[i], y_m_[i]});
  }
  std::sort(sorted_.begin(), sorted_.end(), [](const Entry& a, const Entry& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.index < b.index;
  });
}

}  // namespace vw::traffic

#include "core/interpolation.h"

#include <algorithm>
#include <stdexcept>

namespace vw::core {

LinearTable::LinearTable(std::vector<double> x, std::vector<double> y, const std::string& what)
    : x_(std::move(x)), y_(std::move(y)) {
  if (x_.empty()) throw std::invalid_argument(what + ": table has no points");
  if (x_.size() != y_.size()) {
    throw std::invalid_argument(what + ": " + std::to_string(x_.size()) + " x values but " +
                                std::to_string(y_.size()) + " y values");
  }
  for (std::size_t i = 1; i < x_.size(); ++i) {
    if (!(x_[i] > x_[i - 1])) {
      throw std::invalid_argument(what + ": x values must increase strictly (entry " +
                                  std::to_string(i) + ")");
    }
  }
}

LinearTable::Place LinearTable::place(double x) const {
  Place p;
  const std::size_t n = x_.size();
  if (n == 1 || x <= x_.front()) return p;
  if (x >= x_.back()) {
    p.above_last = true;
    return p;
  }
  // The first x above (as upper_bound finds it; x < back, so there is one): the curves have a
  // handful of points, where a scan beats halving. NaN stops at once and gives NaN.
  std::size_t i = 1;
  while (x_[i] <= x) ++i;
  p.upper = i;
  p.fraction = (x - x_[i - 1]) / (x_[i] - x_[i - 1]);
  return p;
}

bool LinearTable::y_strictly_increasing() const {
  for (std::size_t i = 1; i < y_.size(); ++i) {
    if (!(y_[i] > y_[i - 1])) return false;
  }
  return true;
}

double LinearTable::inverse(double y) const {
  if (!y_strictly_increasing()) throw std::logic_error("LinearTable::inverse: y not increasing");
  if (y_.size() == 1 || y <= y_.front()) return x_.front();
  if (y >= y_.back()) return x_.back();
  const auto upper = std::upper_bound(y_.begin(), y_.end(), y);
  const std::size_t i = static_cast<std::size_t>(upper - y_.begin());
  const double f = (y - y_[i - 1]) / (y_[i] - y_[i - 1]);
  return x_[i - 1] + f * (x_[i] - x_[i - 1]);
}

}  // namespace vw::core

#pragma once
// Piecewise-linear tables: the characteristic curves of the vessel model and measured profiles.
#include <cstddef>
#include <string>
#include <vector>

namespace vw::core {

// y(x) through points with strictly increasing x; clamped outside the table.
class LinearTable {
 public:
  LinearTable() = default;
  // Throws std::invalid_argument (naming `what`) when x is empty, sizes differ or x does not
  // increase strictly.
  LinearTable(std::vector<double> x, std::vector<double> y, const std::string& what = "table");
  static LinearTable constant(double y) { return LinearTable({0.0}, {y}); }

  // Where x lies in the table: what operator() computes before it reads y. Tables with the
  // same x values (a vessel type's curves over one speed grid) share it: y at the same place
  // costs no second search and no second division.
  struct Place {
    std::size_t upper = 0;  // first x above (1 … size − 1); 0: at or below the first, or one point
    double fraction = 0.0;  // of the way from x[upper − 1] to x[upper]
    bool above_last = false;
  };
  Place place(double x) const;
  // y at a place found in this table or in one with the same x values (same_x_as).
  double at(const Place& place) const {
    if (place.above_last) return y_.back();
    if (place.upper == 0) return y_.front();
    return y_[place.upper - 1] + place.fraction * (y_[place.upper] - y_[place.upper - 1]);
  }
  bool same_x_as(const LinearTable& other) const { return x_ == other.x_; }
  double operator()(double x) const { return at(place(x)); }
  // x for a given y on a table whose y increases strictly; clamped. Throws if not monotonic.
  double inverse(double y) const;
  bool empty() const { return x_.empty(); }
  bool y_strictly_increasing() const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_;
  std::vector<double> y_;
};

}  // namespace vw::core

#include "traffic/head_on_windows.h"

#include <algorithm>
#include <cmath>

namespace vw::traffic {

namespace {

// Far more than the rounding of a foot point and its distance (1e-15 of the coordinates).
constexpr double kRounding_m = 1e-6;

}  // namespace

void HeadOnWindows::build(const std::vector<EncounterVessel>& vessels, double range_m) {
  boxes_.clear();
  first_.clear();
  first_.reserve(vessels.size() + 1);
  for (const auto& v : vessels) {
    first_.push_back(boxes_.size());
    const pilot::RoutePath& path = *v.path;
    // The same segments as is_head_on's projection.
    const auto [first, end] =
        path.projection_segments(path.segment_index_at(v.along_m), v.along_m, range_m);
    if (first == end) continue;  // no boxes: never surely off
    const auto& x = path.points_x_m();
    const auto& y = path.points_y_m();
    auto box_of = [&](std::size_t from, std::size_t to) {  // segments [from, to)
      Box b{x[from], x[from], y[from], y[from]};
      for (std::size_t k = from + 1; k <= to; ++k) {
        b.x_min_m = std::min(b.x_min_m, x[k]);
        b.x_max_m = std::max(b.x_max_m, x[k]);
        b.y_min_m = std::min(b.y_min_m, y[k]);
        b.y_max_m = std::max(b.y_max_m, y[k]);
      }
      return b;
    };
    boxes_.push_back(box_of(first, end));
    for (std::size_t s = first; s < end; s += kSegmentsPerBox)
      boxes_.push_back(box_of(s, std::min(s + kSegmentsPerBox, end)));
  }
  first_.push_back(boxes_.size());
}

bool HeadOnWindows::surely_off(std::size_t i, double x_m, double y_m, double distance_m) const {
  const std::size_t first = first_[i], end = first_[i + 1];
  if (first == end || !(std::abs(x_m) < 1e300 && std::abs(y_m) < 1e300)) return false;
  const double limit_m = distance_m + kRounding_m;
  const double limit2_m2 = limit_m * limit_m;
  // A NaN distance compares false: not surely off.
  auto off = [&](const Box& b) {
    const double dx = x_m < b.x_min_m ? b.x_min_m - x_m : x_m > b.x_max_m ? x_m - b.x_max_m : 0.0;
    const double dy = y_m < b.y_min_m ? b.y_min_m - y_m : y_m > b.y_max_m ? y_m - b.y_max_m : 0.0;
    return dx * dx + dy * dy > limit2_m2;
  };
  if (off(boxes_[first])) return true;  // the whole window
  for (std::size_t k = first + 1; k < end; ++k) {
    if (!off(boxes_[k])) return false;
  }
  return true;
}

}  // namespace vw::traffic

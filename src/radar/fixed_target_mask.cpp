#include "radar/fixed_target_mask.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/geodesy.h"

namespace vw::radar {

FixedTargetMask::FixedTargetMask(const FixedTargetSettings& settings, const RadarParameters& p)
    : s_(settings),
      max_range_m_(p.cell_size_m() * p.range_cells),
      echo_length_m_(p.range_resolution_m()),
      azimuth_window_rad_(settings.azimuth_margin_beams * p.horizontal_beam_rad()) {}

void FixedTargetMask::place(const RadarWorld& world, double x_m, double y_m,
                            double true_north_grid_rad) {
  if (placed_ && std::hypot(x_m - x_m_, y_m - y_m_) <= 0.5 * s_.margin_m) return;
  x_m_ = x_m;
  y_m_ = y_m;
  placed_ = true;
  objects_.clear();
  for (const PointObject& o : world.points) {
    const double dx = o.x_m - x_m, dy = o.y_m - y_m, r = std::hypot(dx, dy);
    // Objects just beyond the range still reach into it with their window.
    if (r > max_range_m_ + s_.margin_m) continue;
    objects_.push_back(
        {core::grid_to_true_rad(core::heading_of_rad(dx, dy), true_north_grid_rad), r});
  }
  std::sort(objects_.begin(), objects_.end(), [](const Polar& a, const Polar& b) {
    return a.azimuth_true_rad < b.azimuth_true_rad ||
           (a.azimuth_true_rad == b.azimuth_true_rad && a.range_m < b.range_m);
  });
}

bool FixedTargetMask::masked(double range_m, double azimuth_true_rad) const {
  if (objects_.empty()) return false;
  auto in_window = [&](const Polar& o) {
    return range_m >= o.range_m - s_.margin_m &&
           range_m <= o.range_m + echo_length_m_ + s_.margin_m &&
           std::fabs(core::wrap_pi(azimuth_true_rad - o.azimuth_true_rad)) <= azimuth_window_rad_;
  };
  // The azimuth window [a - w, a + w], split where it wraps through north.
  auto scan = [&](double lo_rad, double hi_rad) {
    auto it = std::lower_bound(objects_.begin(), objects_.end(), lo_rad,
                               [](const Polar& o, double v) { return o.azimuth_true_rad < v; });
    for (; it != objects_.end() && it->azimuth_true_rad <= hi_rad; ++it)
      if (in_window(*it)) return true;
    return false;
  };
  const double w = azimuth_window_rad_, two_pi = 2.0 * core::kPi;
  if (w >= core::kPi) return scan(0.0, two_pi);
  const double lo = azimuth_true_rad - w, hi = azimuth_true_rad + w;
  if (lo < 0.0) return scan(0.0, hi) || scan(lo + two_pi, two_pi);
  if (hi >= two_pi) return scan(lo, two_pi) || scan(0.0, hi - two_pi);
  return scan(lo, hi);
}

}  // namespace vw::radar

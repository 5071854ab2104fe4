#include "world/environment.h"

#include <cmath>

#include "core/angles.h"

namespace vw::world {

FlowVector flow_towards(double speed_mps, double towards_deg) {
  const double a = core::deg_to_rad(towards_deg);
  return FlowVector{speed_mps * std::sin(a), speed_mps * std::cos(a)};
}

std::size_t SeaAndRainSchedule::changes_at(double t_s) const {
  std::size_t n = 0;
  while (n < changes_.size() && changes_[n].first <= t_s + 1e-9) ++n;
  return n;
}

SeaAndRain SeaAndRainSchedule::at(double t_s) const {
  SeaAndRain now;
  for (std::size_t k = 0; k < changes_at(t_s); ++k) {
    if (changes_[k].second.sea_state) now.sea_state = changes_[k].second.sea_state;
    if (changes_[k].second.rain_cells) now.rain_cells = changes_[k].second.rain_cells;
    if (changes_[k].second.wind) now.wind = changes_[k].second.wind;
  }
  return now;
}

}  // namespace vw::world

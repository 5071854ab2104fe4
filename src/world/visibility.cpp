#include "world/visibility.h"

namespace vw::world {

double VisibilitySchedule::at(double t_s) const {
  double now_m = initial_m_;
  for (const auto& [from_s, visibility_m] : changes_) {
    if (from_s > t_s + 1e-9) break;
    now_m = visibility_m;
  }
  return now_m;
}

}  // namespace vw::world

#include "core/true_north_cache.h"

namespace vw::core {

double TrueNorthCache::true_north_grid_rad(const NetGeoreference* georeference, NetPoint p) {
  if (georeference == nullptr) return 0.0;
  const double dx = p.x_m - taken_at_.x_m, dy = p.y_m - taken_at_.y_m;
  if (!taken_ || taken_for_ != georeference || dx * dx + dy * dy > radius_m_ * radius_m_) {
    gamma_rad_ = georeference->true_north_grid_rad(p);
    taken_at_ = p;
    taken_for_ = georeference;
    taken_ = true;
  }
  return gamma_rad_;
}

}  // namespace vw::core

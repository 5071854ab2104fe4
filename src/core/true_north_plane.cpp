#include "core/true_north_plane.h"

namespace vw::core {

TrueNorthPlane TrueNorthPlane::around(const NetGeoreference& geo, NetPoint c) {
  constexpr double kHalfSpanM = 10000.0;
  TrueNorthPlane plane;
  plane.centre = c;
  plane.gamma_rad = geo.true_north_grid_rad(c);
  plane.dgamma_dx_per_m = (geo.true_north_grid_rad({c.x_m + kHalfSpanM, c.y_m}) -
                           geo.true_north_grid_rad({c.x_m - kHalfSpanM, c.y_m})) /
                          (2.0 * kHalfSpanM);
  plane.dgamma_dy_per_m = (geo.true_north_grid_rad({c.x_m, c.y_m + kHalfSpanM}) -
                           geo.true_north_grid_rad({c.x_m, c.y_m - kHalfSpanM})) /
                          (2.0 * kHalfSpanM);
  return plane;
}

}  // namespace vw::core

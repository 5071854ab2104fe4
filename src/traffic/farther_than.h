#pragma once
// std::hypot(dx, dy) > limit, decided by the squares unless they are within rounding of the
// limit (then by hypot itself): the same answer, without hypot's cost for most pairs. Limits
// below 1e-150 m (whose squares lose precision near the subnormals) and above 1e150 m (whose
// squares overflow) go to hypot too.
#include <cmath>

namespace vw::traffic {

inline bool farther_than(double dx_m, double dy_m, double limit_m) {
  if (!(limit_m > 1e-150 && limit_m < 1e150)) return std::hypot(dx_m, dy_m) > limit_m;
  const double d2 = dx_m * dx_m + dy_m * dy_m;
  const double outer_m = limit_m * (1.0 + 1e-9), inner_m = limit_m * (1.0 - 1e-9);
  if (d2 > outer_m * outer_m) return true;
  if (d2 < inner_m * inner_m) return false;
  return std::hypot(dx_m, dy_m) > limit_m;  // also NaN and infinities
}

}  // namespace vw::traffic

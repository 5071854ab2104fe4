#include "core/angles.h"

#include <cmath>

namespace vw::core {

double wrap_two_pi(double angle_rad) {
  // fmod returns its argument unchanged below the divisor: skip the call for the angles of one
  // turn (most of them; the traffic rules wrap heading differences by the million a step).
  double a = std::abs(angle_rad) < 2.0 * kPi ? angle_rad : std::fmod(angle_rad, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  if (a >= 2.0 * kPi) a = 0.0;  // fmod rounding can land exactly on 2π
  return a;
}

double wrap_pi(double angle_rad) {
  double a = wrap_two_pi(angle_rad);
  return a > kPi ? a - 2.0 * kPi : a;
}

double wrap_360(double angle_deg) { return rad_to_deg(wrap_two_pi(deg_to_rad(angle_deg))); }

double heading_of_rad(double east, double north) { return wrap_two_pi(std::atan2(east, north)); }

}  // namespace vw::core

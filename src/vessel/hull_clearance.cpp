#include "vessel/hull_clearance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace vw::vessel {
namespace {

using Point = std::array<double, 2>;
using Hull = std::array<Point, 4>;

Hull hull_of(const VesselType& t, const VesselState& s) {
  const double fx = std::sin(s.heading_rad), fy = std::cos(s.heading_rad);  // forward
  const double sx = fy, sy = -fx;                                           // starboard
  const double h = 0.5 * t.length_m, w = 0.5 * t.beam_m;
  return {Point{s.x_m + h * fx + w * sx, s.y_m + h * fy + w * sy},
          Point{s.x_m + h * fx - w * sx, s.y_m + h * fy - w * sy},
          Point{s.x_m - h * fx - w * sx, s.y_m - h * fy - w * sy},
          Point{s.x_m - h * fx + w * sx, s.y_m - h * fy + w * sy}};
}

double point_segment_distance(const Point& p, const Point& a, const Point& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double f =
      std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p[0] - a[0] - f * dx, p[1] - a[1] - f * dy);
}

// Separating-axis test for two convex quadrilaterals.
bool overlap(const Hull& a, const Hull& b) {
  for (const Hull* h : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const Point& p = (*h)[i];
      const Point& q = (*h)[(i + 1) % 4];
      const double nx = q[1] - p[1], ny = p[0] - q[0];
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const Point& v : a) {
        const double d = nx * v[0] + ny * v[1];
        amin = std::min(amin, d);
        amax = std::max(amax, d);
      }
      for (const Point& v : b) {
        const double d = nx * v[0] + ny * v[1];
        bmin = std::min(bmin, d);
        bmax = std::max(bmax, d);
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

}  // namespace

double hull_clearance_m(const VesselType& type_a, const VesselState& a, const VesselType& type_b,
                        const VesselState& b) {
  const Hull ha = hull_of(type_a, a);
  const Hull hb = hull_of(type_b, b);
  if (overlap(ha, hb)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best = std::min(best, point_segment_distance(ha[i], hb[j], hb[(j + 1) % 4]));
      best = std::min(best, point_segment_distance(hb[i], ha[j], ha[(j + 1) % 4]));
    }
  }
  return best;
}

}  // namespace vw::vessel

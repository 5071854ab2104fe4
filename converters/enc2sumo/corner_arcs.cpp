#include "enc2sumo/corner_arcs.h"

#include <algorithm>
#include <cmath>

namespace vw::converters {

namespace {

double length(XY a, XY b) { return std::hypot(b.x - a.x, b.y - a.y); }

// The arc tangent to a→c at distance t before c and to c→b at t after it, radius r, turning
// left (sign +1) or right (-1) by `turn_rad`; its points from the first tangent point to the
// second.
std::vector<XY> arc_points(XY a, XY c, XY b, double r, double t, double turn_rad, double sign,
                           double max_step_rad) {
  const double la = length(a, c), lb = length(c, b);
  const XY u{(c.x - a.x) / la, (c.y - a.y) / la}, v{(b.x - c.x) / lb, (b.y - c.y) / lb};
  const XY t1{c.x - u.x * t, c.y - u.y * t};
  // Centre: from the first tangent point, a radius to the side the route turns to.
  const XY centre{t1.x - sign * u.y * r, t1.y + sign * u.x * r};
  const double start = std::atan2(t1.y - centre.y, t1.x - centre.x);
  const int steps = std::max(1, static_cast<int>(std::ceil(turn_rad / max_step_rad)));
  std::vector<XY> pts;
  for (int k = 0; k <= steps; ++k) {
    const double phi = start + sign * turn_rad * k / steps;
    pts.push_back({centre.x + r * std::cos(phi), centre.y + r * std::sin(phi)});
  }
  pts.back() = {c.x + v.x * t, c.y + v.y * t};  // exactly on the outgoing segment
  return pts;
}

}  // namespace

std::vector<XY> round_corners(const std::vector<XY>& shape, const CornerArcOptions& options,
                              const std::function<bool(const std::vector<XY>&)>& arc_ok) {
  if (shape.size() < 3) return shape;
  const size_t last = shape.size() - 1;
  // Room a corner may take of the segment from point i to i + 1: half of it between two
  // corners, all but the kept straight where it meets an end.
  auto room_m = [&](size_t i) {
    const double len = length(shape[i], shape[i + 1]);
    if (i == 0 || i + 1 == last) return std::max(0.5 * len, len - options.end_keep_m);
    return 0.5 * len;
  };
  std::vector<XY> out{shape.front()};
  for (size_t i = 1; i < last; ++i) {
    const XY a = shape[i - 1], c = shape[i], b = shape[i + 1];
    const double h_in = std::atan2(c.y - a.y, c.x - a.x), h_out = std::atan2(b.y - c.y, b.x - c.x);
    const double turn = std::remainder(h_out - h_in, 2.0 * M_PI);
    const double turn_rad = std::abs(turn);
    if (turn_rad < options.min_turn_rad || turn_rad > M_PI - 1e-3 || length(a, c) < 1e-6 ||
        length(c, b) < 1e-6) {
      out.push_back(c);
      continue;
    }
    const double tan_half = std::tan(0.5 * turn_rad);
    const double t_max = std::min(room_m(i - 1), room_m(i));
    double r = std::min(options.radius_m, t_max / tan_half);
    bool laid = false;
    for (int attempt = 0; attempt < 4 && !laid; ++attempt, r *= 0.5) {
      const std::vector<XY> arc = arc_points(a, c, b, r, r * tan_half, turn_rad,
                                             turn > 0 ? 1.0 : -1.0, options.max_step_rad);
      if (!arc_ok(arc)) continue;
      for (const XY& p : arc)
        if (length(out.back(), p) > 1e-6) out.push_back(p);  // arcs meeting mid-leg share a point
      laid = true;
    }
    if (!laid) out.push_back(c);
  }
  out.push_back(shape.back());
  return out;
}

}  // namespace vw::converters

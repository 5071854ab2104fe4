#include "traffic/crossing_conflict.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vw::traffic {
namespace {

struct Segment {
  double x0, y0, x1, y1;
  double along0_m;  // distance along the path of (x0, y0)
};

// The pieces of a path between two distances along it, each with its distance along.
std::vector<Segment> segments_between(const pilot::RoutePath& p, double from_m, double to_m) {
  std::vector<Segment> out;
  from_m = std::max(from_m, 0.0);
  to_m = std::min(to_m, p.length_m());
  if (p.empty() || to_m <= from_m) return out;
  const auto& xs = p.points_x_m();
  const auto& ys = p.points_y_m();
  auto [x, y] = p.point_at(from_m);
  double along_m = from_m;
  for (std::size_t k = p.segment_index_at(from_m) + 1; k < xs.size() && along_m < to_m; ++k) {
    const double length_m = std::hypot(xs[k] - x, ys[k] - y);
    if (along_m + length_m >= to_m) {
      const auto [ex, ey] = p.point_at(to_m);
      out.push_back({x, y, ex, ey, along_m});
      break;
    }
    out.push_back({x, y, xs[k], ys[k], along_m});
    along_m += length_m;
    x = xs[k];
    y = ys[k];
  }
  return out;
}

}  // namespace

std::optional<PathCrossing> first_crossing(const pilot::RoutePath& a, double a_from_m,
                                           double a_to_m, const pilot::RoutePath& b,
                                           double b_from_m, double b_to_m, double min_angle_rad) {
  const auto sa = segments_between(a, a_from_m, a_to_m);
  const auto sb = segments_between(b, b_from_m, b_to_m);
  if (sb.empty()) return std::nullopt;
  double bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;  // b's bounding box
  for (const auto& s : sb) {
    bx0 = std::min({bx0, s.x0, s.x1});
    by0 = std::min({by0, s.y0, s.y1});
    bx1 = std::max({bx1, s.x0, s.x1});
    by1 = std::max({by1, s.y0, s.y1});
  }
  for (const auto& p : sa) {
    if (std::max(p.x0, p.x1) < bx0 || std::min(p.x0, p.x1) > bx1 || std::max(p.y0, p.y1) < by0 ||
        std::min(p.y0, p.y1) > by1) {
      continue;
    }
    const double px = p.x1 - p.x0, py = p.y1 - p.y0;
    const double p_length_m = std::hypot(px, py);
    std::optional<PathCrossing> best;
    for (const auto& q : sb) {
      const double qx = q.x1 - q.x0, qy = q.y1 - q.y0;
      const double q_length_m = std::hypot(qx, qy);
      const double cross = px * qy - py * qx;
      if (std::abs(cross) < 1e-9 * p_length_m * q_length_m + 1e-12) continue;  // parallel
      const double rx = q.x0 - p.x0, ry = q.y0 - p.y0;
      const double u = (rx * qy - ry * qx) / cross;  // along p, 0..1
      const double w = (rx * py - ry * px) / cross;  // along q, 0..1
      if (u < 0.0 || u > 1.0 || w < 0.0 || w > 1.0) continue;
      const double sin_angle = std::abs(cross) / (p_length_m * q_length_m);
      const double cos_angle = (px * qx + py * qy) / (p_length_m * q_length_m);
      const double angle_rad = std::atan2(sin_angle, cos_angle);
      if (angle_rad < min_angle_rad || angle_rad > M_PI - min_angle_rad) continue;
      const PathCrossing c{p.along0_m + u * p_length_m, q.along0_m + w * q_length_m, angle_rad};
      if (!best || c.a_along_m < best->a_along_m) best = c;
    }
    if (best) return best;  // segments come in order along a: the first one found is first
  }
  return std::nullopt;
}

CrossingShift offset_crossing_shift(double a_heading_rad, double b_heading_rad, double a_offset_m,
                                    double b_offset_m) {
  // East, north: direction (sin h, cos h), starboard (cos h, −sin h). The offset lines meet
  // where a_offset·n_a + s·u_a = b_offset·n_b + r·u_b.
  const double ua_x = std::sin(a_heading_rad), ua_y = std::cos(a_heading_rad);
  const double ub_x = std::sin(b_heading_rad), ub_y = std::cos(b_heading_rad);
  const double w_x = b_offset_m * ub_y - a_offset_m * ua_y;
  const double w_y = -b_offset_m * ub_x + a_offset_m * ua_x;
  const double cross_ab = ua_x * ub_y - ua_y * ub_x;
  if (std::abs(cross_ab) < 0.1) return {};  // (nearly) parallel: no single crossing
  return {(w_x * ub_y - w_y * ub_x) / cross_ab, (w_x * ua_y - w_y * ua_x) / cross_ab};
}

ConflictZone conflict_zone(const HullAlong& own, double point_along_m, double other_beam_m,
                           double angle_rad, double margin_m, double shift_m) {
  // Crossing at θ, the own hull reaches into a band of half width h around the other's path
  // while its centre line is within h / sin θ of the point; its own beam adds half a beam over
  // sin θ (an upper bound of the corner's reach).
  const double sin_angle = std::max(std::sin(angle_rad), 0.1);
  const double half_m = (0.5 * other_beam_m + 0.5 * own.beam_m + margin_m) / sin_angle;
  const double start_m = point_along_m + std::min(shift_m, 0.0) - half_m;
  const double end_m = point_along_m + std::max(shift_m, 0.0) + half_m;
  return {start_m - (own.along_m + 0.5 * own.length_m), end_m - (own.along_m - 0.5 * own.length_m)};
}

}  // namespace vw::traffic

#include "sensors/ray_world.h"

#include <algorithm>
#include <cmath>

namespace vw::sensors {
std::optional<double> ray_segment(core::NetPoint o, double dx, double dy, const Segment& s,
                                  double max_t) {
  const double ex = s.b.x_m - s.a.x_m, ey = s.b.y_m - s.a.y_m;
  const double denom = dx * ey - dy * ex;            // cross(d, e)
  if (std::abs(denom) < 1e-12) return std::nullopt;  // parallel: a grazing ray sees nothing
  const double wx = s.a.x_m - o.x_m, wy = s.a.y_m - o.y_m;
  const double t = (wx * ey - wy * ex) / denom;
  const double u = (wx * dy - wy * dx) / denom;
  if (t < 0.0 || t > max_t || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

SegmentGrid::SegmentGrid(std::vector<Segment> segments, double cell_m)
    : segments_(std::move(segments)), grid_(cell_m) {
  std::vector<Box> boxes;
  boxes.reserve(segments_.size());
  for (const Segment& s : segments_) {
    boxes.push_back({std::min(s.a.x_m, s.b.x_m), std::min(s.a.y_m, s.b.y_m),
                     std::max(s.a.x_m, s.b.x_m), std::max(s.a.y_m, s.b.y_m)});
  }
  grid_.build(boxes);
}

void SegmentGrid::segments_near(double x0, double y0, double x1, double y1,
                                std::vector<const Segment*>& out) const {
  grid_.for_each_near(x0, y0, x1, y1, [&](std::uint32_t k) { out.push_back(&segments_[k]); });
}

void RayWorld::update(const vessel::TrafficView& view) {
  hulls_.clear();
  boxes_.clear();
  for (const auto& v : view.vessels) {
    const auto& s = v.state;
    const double hl = 0.5 * v.type.length_m, hb = 0.5 * v.type.beam_m;
    const double sn = std::sin(s.heading_rad), cs = std::cos(s.heading_rad);
    auto corner = [&](double f, double st) {
      return core::NetPoint{s.x_m + f * sn + st * cs, s.y_m + f * cs - st * sn};
    };
    const core::NetPoint bs = corner(hl, hb), bp = corner(hl, -hb), ss = corner(-hl, hb),
                         sp = corner(-hl, -hb);
    const double r = std::hypot(hl, hb);
    hulls_.push_back(Hull{v.id, {s.x_m, s.y_m}, r, {{bp, bs}, {bs, ss}, {ss, sp}, {sp, bp}}});
    boxes_.push_back({s.x_m - r, s.y_m - r, s.x_m + r, s.y_m + r});
  }
  grid_.build(boxes_);
  seen_.assign(hulls_.size(), 0);
  cast_count_ = 0;
}

std::optional<double> RayWorld::cast(core::NetPoint o, double bearing_rad, double max_range_m,
                                     std::string_view exclude_id) const {
  const double dx = std::sin(bearing_rad), dy = std::cos(bearing_rad);
  const double ex = o.x_m + dx * max_range_m, ey = o.y_m + dy * max_range_m;
  const double x0 = std::min(o.x_m, ex), x1 = std::max(o.x_m, ex), y0 = std::min(o.y_m, ey),
               y1 = std::max(o.y_m, ey);
  std::optional<double> best;
  auto consider = [&](const Segment& s) {
    const auto t = ray_segment(o, dx, dy, s, best ? *best : max_range_m);
    if (t) best = t;
  };
  // The nearest hit is the smallest t of all sides hit, whatever the order they are tested in.
  if (++cast_count_ == 0) {  // wrapped: forget the old marks
    std::fill(seen_.begin(), seen_.end(), 0);
    cast_count_ = 1;
  }
  grid_.for_each_near(x0, y0, x1, y1, [&](std::uint32_t k) {
    if (seen_[k] == cast_count_) return;  // the same hull in a neighbouring cell
    seen_[k] = cast_count_;
    const Hull& h = hulls_[k];
    // Skip hulls whose circle the ray passes by (with a margin: only sure misses go).
    const double cx = h.centre.x_m - o.x_m, cy = h.centre.y_m - o.y_m;
    const double along = std::clamp(cx * dx + cy * dy, 0.0, max_range_m);
    const double px = cx - along * dx, py = cy - along * dy;
    const double reach = h.radius_m + 1e-6 * (1.0 + max_range_m);
    if (px * px + py * py > reach * reach) return;
    if (h.id == exclude_id) return;
    for (const auto& s : h.sides) consider(s);
  });
  if (lines_) {
    scratch_.clear();
    lines_->segments_near(x0, y0, x1, y1, scratch_);
    for (const Segment* s : scratch_) consider(*s);
  }
  return best;
}

}  // namespace vw::sensors

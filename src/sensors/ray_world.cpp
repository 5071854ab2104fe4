#include "sensors/ray_world.h"

#include <algorithm>
#include <cmath>

namespace vw::sensors {
namespace {

std::int64_t cell_of(double v, double cell) { return static_cast<std::int64_t>(std::floor(v / cell)); }

}  // namespace

std::optional<double> ray_segment(core::NetPoint o, double dx, double dy, const Segment& s, double max_t) {
  const double ex = s.b.x_m - s.a.x_m, ey = s.b.y_m - s.a.y_m;
  const double denom = dx * ey - dy * ex;  // cross(d, e)
  if (std::abs(denom) < 1e-12) return std::nullopt;  // parallel: a grazing ray sees nothing
  const double wx = s.a.x_m - o.x_m, wy = s.a.y_m - o.y_m;
  const double t = (wx * ey - wy * ex) / denom;
  const double u = (wx * dy - wy * dx) / denom;
  if (t < 0.0 || t > max_t || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

SegmentGrid::SegmentGrid(std::vector<Segment> segments, double cell_m)
    : segments_(std::move(segments)), cell_m_(cell_m) {
  for (std::uint32_t k = 0; k < segments_.size(); ++k) {
    const Segment& s = segments_[k];
    const auto i0 = cell_of(std::min(s.a.x_m, s.b.x_m), cell_m_), i1 = cell_of(std::max(s.a.x_m, s.b.x_m), cell_m_);
    const auto j0 = cell_of(std::min(s.a.y_m, s.b.y_m), cell_m_), j1 = cell_of(std::max(s.a.y_m, s.b.y_m), cell_m_);
    for (auto i = i0; i <= i1; ++i) {
      for (auto j = j0; j <= j1; ++j) cells_[key(i, j)].push_back(k);
    }
  }
}

void SegmentGrid::segments_near(double x0, double y0, double x1, double y1, std::vector<const Segment*>& out) const {
  for (auto i = cell_of(x0, cell_m_); i <= cell_of(x1, cell_m_); ++i) {
    for (auto j = cell_of(y0, cell_m_); j <= cell_of(y1, cell_m_); ++j) {
      const auto it = cells_.find(key(i, j));
      if (it == cells_.end()) continue;
      for (auto k : it->second) out.push_back(&segments_[k]);
    }
  }
}

void RayWorld::update(const vessel::TrafficView& view) {
  hulls_.clear();
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  for (const auto& v : view.vessels) {
    const auto& s = v.state;
    const double hl = 0.5 * v.type.length_m, hb = 0.5 * v.type.beam_m;
    const double sn = std::sin(s.heading_rad), cs = std::cos(s.heading_rad);
    auto corner = [&](double f, double st) {
      return core::NetPoint{s.x_m + f * sn + st * cs, s.y_m + f * cs - st * sn};
    };
    const core::NetPoint bs = corner(hl, hb), bp = corner(hl, -hb), ss = corner(-hl, hb), sp = corner(-hl, -hb);
    const double r = std::hypot(hl, hb);
    hulls_.push_back(Hull{v.id, {s.x_m, s.y_m}, r, {{bp, bs}, {bs, ss}, {ss, sp}, {sp, bp}}});
    if (hulls_.size() == 1) {
      x0 = s.x_m - r, x1 = s.x_m + r, y0 = s.y_m - r, y1 = s.y_m + r;
    } else {
      x0 = std::min(x0, s.x_m - r), x1 = std::max(x1, s.x_m + r);
      y0 = std::min(y0, s.y_m - r), y1 = std::max(y1, s.y_m + r);
    }
  }
  // A fleet spread over a whole sea gets coarser cells: at most ~4 M cells.
  HullGrid& g = grid_;
  g.cell_m = cell_m_;
  const double area = std::max(1.0, (x1 - x0) * (y1 - y0));
  if (area / (g.cell_m * g.cell_m) > 4e6) g.cell_m = std::sqrt(area / 4e6);
  g.x0_m = x0;
  g.y0_m = y0;
  g.nx = hulls_.empty() ? 0 : cell_of(x1 - x0, g.cell_m) + 1;
  g.ny = hulls_.empty() ? 0 : cell_of(y1 - y0, g.cell_m) + 1;
  g.start.assign(static_cast<std::size_t>(g.nx * g.ny + 1), 0);
  auto for_cells = [&](const Hull& h, auto&& f) {
    const auto i0 = cell_of(h.centre.x_m - h.radius_m - g.x0_m, g.cell_m), i1 = cell_of(h.centre.x_m + h.radius_m - g.x0_m, g.cell_m);
    const auto j0 = cell_of(h.centre.y_m - h.radius_m - g.y0_m, g.cell_m), j1 = cell_of(h.centre.y_m + h.radius_m - g.y0_m, g.cell_m);
    for (auto j = std::max<std::int64_t>(j0, 0); j <= std::min(j1, g.ny - 1); ++j) {
      for (auto i = std::max<std::int64_t>(i0, 0); i <= std::min(i1, g.nx - 1); ++i) f(static_cast<std::size_t>(j * g.nx + i));
    }
  };
  for (const Hull& h : hulls_) for_cells(h, [&](std::size_t c) { ++g.start[c + 1]; });
  for (std::size_t c = 1; c < g.start.size(); ++c) g.start[c] += g.start[c - 1];
  g.items.resize(g.start.back());
  std::vector<std::uint32_t>& fill = scratch_fill_;
  fill.assign(g.start.begin(), g.start.end() - 1);
  for (std::uint32_t k = 0; k < hulls_.size(); ++k) for_cells(hulls_[k], [&](std::size_t c) { g.items[fill[c]++] = k; });
  seen_.assign(hulls_.size(), 0);
  cast_count_ = 0;
}

std::optional<double> RayWorld::cast(core::NetPoint o, double bearing_rad, double max_range_m,
                                     std::string_view exclude_id) const {
  const double dx = std::sin(bearing_rad), dy = std::cos(bearing_rad);
  const double ex = o.x_m + dx * max_range_m, ey = o.y_m + dy * max_range_m;
  const double x0 = std::min(o.x_m, ex), x1 = std::max(o.x_m, ex), y0 = std::min(o.y_m, ey), y1 = std::max(o.y_m, ey);
  std::optional<double> best;
  auto consider = [&](const Segment& s) {
    const auto t = ray_segment(o, dx, dy, s, best ? *best : max_range_m);
    if (t) best = t;
  };
  // The nearest hit is the smallest t of all sides hit, whatever the order they are tested in.
  const HullGrid& g = grid_;
  if (++cast_count_ == 0) {  // wrapped: forget the old marks
    std::fill(seen_.begin(), seen_.end(), 0);
    cast_count_ = 1;
  }
  const auto i0 = std::max<std::int64_t>(cell_of(x0 - g.x0_m, g.cell_m), 0), i1 = std::min(cell_of(x1 - g.x0_m, g.cell_m), g.nx - 1);
  const auto j0 = std::max<std::int64_t>(cell_of(y0 - g.y0_m, g.cell_m), 0), j1 = std::min(cell_of(y1 - g.y0_m, g.cell_m), g.ny - 1);
  for (auto j = j0; j <= j1; ++j) {
    for (auto i = i0; i <= i1; ++i) {
      const auto c = static_cast<std::size_t>(j * g.nx + i);
      for (std::uint32_t n = g.start[c]; n < g.start[c + 1]; ++n) {
        const std::uint32_t k = g.items[n];
        if (seen_[k] == cast_count_) continue;  // the same hull in a neighbouring cell
        seen_[k] = cast_count_;
        const Hull& h = hulls_[k];
        // Skip hulls whose circle the ray passes by (with a margin: only sure misses go).
        const double cx = h.centre.x_m - o.x_m, cy = h.centre.y_m - o.y_m;
        const double along = std::clamp(cx * dx + cy * dy, 0.0, max_range_m);
        const double px = cx - along * dx, py = cy - along * dy;
        const double reach = h.radius_m + 1e-6 * (1.0 + max_range_m);
        if (px * px + py * py > reach * reach) continue;
        if (h.id == exclude_id) continue;
        for (const auto& s : h.sides) consider(s);
      }
    }
  }
  if (lines_) {
    scratch_.clear();
    lines_->segments_near(x0, y0, x1, y1, scratch_);
    for (const Segment* s : scratch_) consider(*s);
  }
  return best;
}

}  // namespace vw::sensors

#include "pilot/route_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/angles.h"

namespace vw::pilot {

void RoutePath::append_lane(const std::string& edge_id, int lane_index, double speed_limit_mps,
                            const std::vector<std::pair<double, double>>& shape_xy_m,
                            double width_m) {
  edges_.push_back(RouteEdge{edge_id, lane_index, speed_limit_mps, length_m(), width_m});
  for (const auto& [x, y] : shape_xy_m) push_point(x, y);
  // The lane begins where its first point landed (after the junction's joining segment).
  if (!shape_xy_m.empty() && edges_.size() > 1) {
    const auto& first = shape_xy_m.front();
    for (std::size_t i = x_.size(); i-- > 0;) {
      if (x_[i] == first.first && y_[i] == first.second) {
        edges_.back().start_m = along_[i];
        break;
      }
    }
  }
  if (edges_.size() > 1 && edges_.back().start_m < edges_[edges_.size() - 2].start_m)
    starts_in_order_ = false;
}

void RoutePath::append_connector(const std::vector<std::pair<double, double>>& shape_xy_m) {
  for (const auto& [x, y] : shape_xy_m) push_point(x, y);
}

void RoutePath::push_point(double x_m, double y_m) {
  if (x_.empty()) {
    along_.push_back(0.0);
    point_at_index_.push_back(0);
  } else {
    const double d = std::hypot(x_m - x_.back(), y_m - y_.back());
    if (d < 1e-6) return;
    heading_rad_.push_back(core::heading_of_rad(x_m - x_.back(), y_m - y_.back()));
    along_.push_back(along_.back() + d);
    // Index entries whose start the new point passes: the point before it is the last one at or
    // before them (the new point itself for a start it lands on exactly).
    const auto last = static_cast<std::uint32_t>(x_.size());
    while (static_cast<double>(point_at_index_.size()) * kIndexStep_m <= along_.back()) {
      const double start_m = static_cast<double>(point_at_index_.size()) * kIndexStep_m;
      point_at_index_.push_back(start_m < along_.back() ? last - 1 : last);
    }
  }
  x_.push_back(x_m);
  y_.push_back(y_m);
}

// The segment whose start is the last point at or before along_m (what a search by halves of
// along_ finds), clamped to the first and the last segment; NaN gives the last, as that search.
std::size_t RoutePath::segment_at(double along_m) const {
  if (x_.size() < 2) return 0;
  const std::size_t last_segment = x_.size() - 2;
  if (!(along_m < along_[last_segment])) return last_segment;
  if (!(along_m > 0.0)) return 0;
  // 0 < along_m < along_[last_segment]: start from the index entry and walk to the segment
  // (backwards only if the division rounded up onto the next entry).
  const std::size_t entry =
      std::min(static_cast<std::size_t>(along_m / kIndexStep_m), point_at_index_.size() - 1);
  std::size_t i = point_at_index_[entry];
  while (along_[i] > along_m) --i;
  while (along_[i + 1] <= along_m) ++i;
  return i;
}

PathProjection RoutePath::project(double x_m, double y_m, std::size_t hint, double from_along_m,
                                  double window_m) const {
  PathProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  const auto [first, end] = projection_segments(hint, from_along_m, window_m);
  for (std::size_t i = first; i < end; ++i) {
    const double sx = x_[i + 1] - x_[i];
    const double sy = y_[i + 1] - y_[i];
    const double len2 = sx * sx + sy * sy;
    const double f = std::clamp(((x_m - x_[i]) * sx + (y_m - y_[i]) * sy) / len2, 0.0, 1.0);
    const double fx = x_[i] + f * sx;
    const double fy = y_[i] + f * sy;
    const double d2 = (x_m - fx) * (x_m - fx) + (y_m - fy) * (y_m - fy);
    if (d2 < best_d2) {
      best_d2 = d2;
      best.segment = i;
      best.along_m = along_[i] + f * std::sqrt(len2);
      // Cross product sign: the point is to starboard when it lies right of the direction.
      const double cross = sx * (y_m - y_[i]) - sy * (x_m - x_[i]);
      best.cross_track_m = (cross < 0.0 ? 1.0 : -1.0) * std::sqrt(d2);
    }
  }
  return best;
}

std::pair<std::size_t, std::size_t> RoutePath::projection_segments(std::size_t hint,
                                                                   double from_along_m,
                                                                   double window_m) const {
  if (x_.size() < 2) return {0, 0};
  const std::size_t first = std::min(hint, x_.size() - 2);
  const double limit = std::max(from_along_m, along_[first]) + window_m;
  std::size_t end = first;
  while (end + 1 < x_.size() && along_[end] <= limit) ++end;
  return {first, end};
}

std::pair<double, double> RoutePath::point_at(double along_m) const {
  if (x_.empty()) return {0.0, 0.0};
  if (x_.size() == 1) return {x_[0], y_[0]};
  const double s = std::clamp(along_m, 0.0, length_m());
  const std::size_t i = segment_at(s);
  const double len = along_[i + 1] - along_[i];
  const double f = len > 0.0 ? (s - along_[i]) / len : 0.0;
  return {x_[i] + f * (x_[i + 1] - x_[i]), y_[i] + f * (y_[i + 1] - y_[i])};
}

double RoutePath::heading_at_rad(double along_m) const {
  if (x_.size() < 2) return 0.0;
  return heading_rad_[segment_at(std::clamp(along_m, 0.0, length_m()))];
}

std::size_t RoutePath::edge_index_at(double along_m) const {
  if (edges_.empty()) throw std::logic_error("RoutePath::edge_at on a path without edges");
  // The last edge that starts at or before along_m (the edges start in path order); before the
  // second edge, and for NaN, the first.
  if (!starts_in_order_) {
    std::size_t i = 0;
    while (i + 1 < edges_.size() && edges_[i + 1].start_m <= along_m) ++i;
    return i;
  }
  if (edges_.size() == 1 || !(edges_[1].start_m <= along_m)) return 0;
  const auto after = std::upper_bound(edges_.begin() + 1, edges_.end(), along_m,
                                      [](double a, const RouteEdge& e) { return a < e.start_m; });
  return static_cast<std::size_t>(after - edges_.begin()) - 1;
}

const RouteEdge& RoutePath::edge_at(double along_m) const { return edges_[edge_index_at(along_m)]; }

double RoutePath::min_width_m(double from_along_m, double to_along_m) const {
  double width = 1e300;
  for (std::size_t i = edge_index_at(from_along_m); i < edges_.size(); ++i) {
    if (edges_[i].start_m > to_along_m) break;
    width = std::min(width, edges_[i].width_m);
  }
  return width;
}

}  // namespace vw::pilot

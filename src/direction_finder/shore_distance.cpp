#include "direction_finder/shore_distance.h"

#include <algorithm>
#include <cmath>

namespace vw::direction_finder {

namespace {

double point_segment_m(core::NetPoint p, const world::ShoreSegment& s) {
  const double dx = s.second.x_m - s.first.x_m, dy = s.second.y_m - s.first.y_m;
  const double len2 = dx * dx + dy * dy;
  double f = len2 > 0 ? ((p.x_m - s.first.x_m) * dx + (p.y_m - s.first.y_m) * dy) / len2 : 0.0;
  f = std::clamp(f, 0.0, 1.0);
  return std::hypot(p.x_m - (s.first.x_m + f * dx), p.y_m - (s.first.y_m + f * dy));
}

}  // namespace

ShoreDistance::ShoreDistance(const std::string& world_file, double search_m)
    : ShoreDistance(world::shore_segments(world::read_world_file(world_file)), search_m) {}

ShoreDistance::ShoreDistance(std::vector<world::ShoreSegment> segments, double search_m)
    : segments_(std::move(segments)), search_m_(search_m), grid_(std::max(100.0, search_m)) {
  index();
}

void ShoreDistance::index() {
  std::vector<sensors::Box> boxes;
  boxes.reserve(segments_.size());
  for (const auto& [a, b] : segments_)
    boxes.push_back({std::min(a.x_m, b.x_m), std::min(a.y_m, b.y_m), std::max(a.x_m, b.x_m),
                     std::max(a.y_m, b.y_m)});
  grid_.build(boxes);
}

double ShoreDistance::distance_m(core::NetPoint p) const {
  double best = -1.0;
  grid_.for_each_near(p.x_m - search_m_, p.y_m - search_m_, p.x_m + search_m_, p.y_m + search_m_,
                      [&](std::uint32_t k) {
                        const double d = point_segment_m(p, segments_[k]);
                        if (d <= search_m_ && (best < 0 || d < best)) best = d;
                      });
  return best;
}

}  // namespace vw::direction_finder

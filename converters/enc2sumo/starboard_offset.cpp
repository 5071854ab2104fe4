#include "enc2sumo/starboard_offset.h"

#include <algorithm>
#include <cmath>

namespace vw::converters {

std::vector<XY> offset_to_starboard(const std::vector<XY>& shape, double offset_m) {
  if (shape.size() < 2 || offset_m == 0.0) return shape;
  // Right-hand unit normal of each segment.
  std::vector<XY> normal;
  for (size_t i = 0; i + 1 < shape.size(); ++i) {
    const double dx = shape[i + 1].x - shape[i].x, dy = shape[i + 1].y - shape[i].y;
    const double len = std::max(std::hypot(dx, dy), 1e-9);
    normal.push_back({dy / len, -dx / len});
  }
  std::vector<XY> out;
  for (size_t i = 0; i < shape.size(); ++i) {
    const XY a = normal[i == 0 ? 0 : i - 1], b = normal[std::min(i, normal.size() - 1)];
    // The mitre: along the mean normal, as far as keeps both segments offset_m away.
    XY m{a.x + b.x, a.y + b.y};
    const double m_len = std::hypot(m.x, m.y);
    if (m_len < 1e-9) {
      m = a;
    } else {
      m = {m.x / m_len, m.y / m_len};
    }
    const double cos_half = std::max(m.x * a.x + m.y * a.y, 0.25);  // at most 4 x on a hairpin
    out.push_back({shape[i].x + m.x * offset_m / cos_half, shape[i].y + m.y * offset_m / cos_half});
  }
  return out;
}

}  // namespace vw::converters

#include "world/chart_depth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "world/world_file.h"

namespace vw::world {
namespace {

using nlohmann::json;

struct EdgeXY {
  double x0_m, y0_m, x1_m, y1_m;
};

// Boundary edges of a GeoJSON (Multi)Polygon, all rings together: the even-odd rule over
// every ring of every part gives holes and islands without telling outer from inner rings.
void append_edges(const json& rings, std::vector<EdgeXY>& out) {
  for (const auto& ring : rings) {
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const double x0 = ring[i].at(0).get<double>(), y0 = ring[i].at(1).get<double>();
      const double x1 = ring[i + 1].at(0).get<double>(), y1 = ring[i + 1].at(1).get<double>();
      if (y0 != y1) out.push_back({x0, y0, x1, y1});  // horizontal edges never cross a ray along x
    }
    // GeoJSON rings are closed; close an open one rather than leak a gap.
    if (ring.size() >= 3 && ring.front() != ring.back()) {
      const auto& a = ring.back();
      const auto& b = ring.front();
      if (a.at(1) != b.at(1))
        out.push_back({a.at(0).get<double>(), a.at(1).get<double>(), b.at(0).get<double>(),
                       b.at(1).get<double>()});
    }
  }
}

int priority(ChartAreaKind k) {
  switch (k) {
    case ChartAreaKind::kLand:
      return 3;
    case ChartAreaKind::kDredgedArea:
      return 2;
    case ChartAreaKind::kDepthArea:
      return 1;
    default:
      return 0;
  }
}

}  // namespace

ChartDepth::ChartDepth(const std::string& world_file) : world_file_(world_file) {
  const json w = read_world_file(world_file);

  std::vector<std::pair<Area, std::vector<EdgeXY>>> parsed;
  try {
    for (const auto& f : w.at("features")) {
      const json& props = f.at("properties");
      const std::string cls = props.value("class", "");
      Area a{ChartAreaKind::kUncharted, 0.0, 0.0};
      if (cls == "DEPARE")
        a.kind = ChartAreaKind::kDepthArea;
      else if (cls == "DRGARE")
        a.kind = ChartAreaKind::kDredgedArea;
      else if (cls == "LNDARE")
        a.kind = ChartAreaKind::kLand;
      else
        continue;
      const json& g = f.at("geometry");
      const std::string type = g.value("type", "");
      if (type != "Polygon" && type != "MultiPolygon") continue;  // land points, land lines
      if (a.kind != ChartAreaKind::kLand) {
        // DRVAL1 is mandatory in S-57 for depth areas; a dredged area may lack it (depth unknown).
        if (!props.contains("DRVAL1") || !props.at("DRVAL1").is_number()) continue;
        a.drval1_m = props.at("DRVAL1").get<double>();
        a.drval2_m = props.contains("DRVAL2") && props.at("DRVAL2").is_number()
                         ? props.at("DRVAL2").get<double>()
                         : a.drval1_m;
      }
      std::vector<EdgeXY> edges;
      if (type == "Polygon")
        append_edges(g.at("coordinates"), edges);
      else
        for (const auto& part : g.at("coordinates")) append_edges(part, edges);
      if (edges.empty()) continue;
      (a.kind == ChartAreaKind::kLand ? land_area_count_ : depth_area_count_) += 1;
      parsed.emplace_back(a, std::move(edges));
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(world_file + ": unexpected feature layout: " + e.what());
  }
  if (depth_area_count_ == 0) {
    throw std::runtime_error(world_file + ": no depth areas (DEPARE/DRGARE polygons with DRVAL1)");
  }

  double min_y = std::numeric_limits<double>::max(), max_y = -min_y;
  for (const auto& [a, edges] : parsed) {
    for (const auto& e : edges) {
      min_y = std::min({min_y, e.y0_m, e.y1_m});
      max_y = std::max({max_y, e.y0_m, e.y1_m});
    }
  }
  min_y_m_ = min_y;
  strips_.resize(static_cast<std::size_t>((max_y - min_y) / strip_height_m_) + 1);

  // Each area's edges go to every strip their y span touches; a point's ray along +x can only
  // cross edges spanning its y, which all sit in its own strip.
  for (const auto& [a, edges] : parsed) {
    const auto area_index = static_cast<std::uint32_t>(areas_.size());
    areas_.push_back(a);
    std::vector<std::vector<Edge>> per_strip(strips_.size());
    std::size_t first = strips_.size(), last = 0;
    for (const auto& e : edges) {
      const auto s0 =
          static_cast<std::size_t>((std::min(e.y0_m, e.y1_m) - min_y_m_) / strip_height_m_);
      const auto s1 = std::min(
          strips_.size() - 1,
          static_cast<std::size_t>((std::max(e.y0_m, e.y1_m) - min_y_m_) / strip_height_m_));
      for (std::size_t s = s0; s <= s1; ++s)
        per_strip[s].push_back({e.x0_m, e.y0_m, e.x1_m, e.y1_m});
      first = std::min(first, s0);
      last = std::max(last, s1);
    }
    for (std::size_t s = first; s <= last; ++s) {
      if (per_strip[s].empty()) continue;
      StripPolygon sp{area_index, std::numeric_limits<double>::max(),
                      -std::numeric_limits<double>::max(),
                      static_cast<std::uint32_t>(edges_.size()),
                      static_cast<std::uint32_t>(per_strip[s].size())};
      for (const auto& e : per_strip[s]) {
        sp.min_x_m = std::min({sp.min_x_m, e.x0_m, e.x1_m});
        sp.max_x_m = std::max({sp.max_x_m, e.x0_m, e.x1_m});
        edges_.push_back(e);
      }
      strips_[s].push_back(sp);
    }
  }
}

bool ChartDepth::inside(const StripPolygon& s, core::NetPoint p) const {
  // Crossing number of a ray from p towards +x (even-odd rule).
  bool in = false;
  const Edge* e = edges_.data() + s.first_edge;
  for (std::uint32_t i = 0; i < s.edge_count; ++i, ++e) {
    if ((e->y0_m > p.y_m) == (e->y1_m > p.y_m)) continue;
    const double x = e->x0_m + (p.y_m - e->y0_m) * (e->x1_m - e->x0_m) / (e->y1_m - e->y0_m);
    if (x > p.x_m) in = !in;
  }
  return in;
}

ChartAreaAt ChartDepth::area_at(core::NetPoint p) const {
  ChartAreaAt best;
  if (!(p.y_m >= min_y_m_)) return best;  // also NaN
  const auto s = static_cast<std::size_t>((p.y_m - min_y_m_) / strip_height_m_);
  if (s >= strips_.size()) return best;
  for (const auto& sp : strips_[s]) {
    if (p.x_m < sp.min_x_m || p.x_m > sp.max_x_m) continue;
    const Area& a = areas_[sp.area];
    const int pa = priority(a.kind), pb = priority(best.kind);
    if (pa < pb || (pa == pb && a.drval1_m >= best.drval1_m)) continue;  // cannot win
    if (!inside(sp, p)) continue;
    best = {a.kind, a.drval1_m, a.drval2_m};
  }
  return best;
}

std::optional<double> ChartDepth::depth_m(core::NetPoint p) const {
  const ChartAreaAt a = area_at(p);
  if (a.kind == ChartAreaKind::kDepthArea || a.kind == ChartAreaKind::kDredgedArea)
    return a.drval1_m;
  return std::nullopt;
}

}  // namespace vw::world

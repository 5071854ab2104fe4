#include "radar/radar_world.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "world/world_file.h"

namespace vw::radar {

using nlohmann::json;

void RadarWorld::add_wall(const Wall& w) {
  walls.push_back(w);
  max_height_m = std::max(max_height_m, w.top_m);
}

void RadarWorld::add_point(const PointObject& p) {
  points.push_back(p);
  max_height_m = std::max(max_height_m, p.height_m);
}

void RadarWorld::add_land_polygon(const std::vector<std::vector<double>>& ring, bool reflective) {
  if (ring.size() < 3) return;
  land_rings.push_back(ring);
  const std::size_t n = ring.size();
  const bool closed = ring.front() == ring.back();
  for (std::size_t i = 0; i + 1 < n + (closed ? 0 : 1); ++i) {
    const auto& a = ring[i];
    const auto& b = ring[(i + 1) % n];
    if (a == b) continue;
    add_wall({a[0], a[1], b[0], b[1], land_height_m, WallKind::kLand, reflective, false, true});
  }
}

namespace {

// Rings of a (Multi)Polygon / lines of a (Multi)LineString as vertex lists.
void collect(const json& g, std::vector<std::vector<std::vector<double>>>& rings,
             std::vector<std::vector<std::vector<double>>>& lines) {
  const std::string type = g.at("type").get<std::string>();
  auto ring_of = [](const json& a) {
    std::vector<std::vector<double>> r;
    for (const auto& p : a) r.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    return r;
  };
  if (type == "Polygon") {
    for (const auto& r : g.at("coordinates")) rings.push_back(ring_of(r));
  } else if (type == "MultiPolygon") {
    for (const auto& p : g.at("coordinates"))
      for (const auto& r : p) rings.push_back(ring_of(r));
  } else if (type == "LineString") {
    lines.push_back(ring_of(g.at("coordinates")));
  } else if (type == "MultiLineString") {
    for (const auto& l : g.at("coordinates")) lines.push_back(ring_of(l));
  } else if (type == "GeometryCollection") {
    for (const auto& part : g.at("geometries")) collect(part, rings, lines);
  }
}

double number_or(const json& props, const char* key, double fallback) {
  if (props.contains(key) && props.at(key).is_number()) return props.at(key).get<double>();
  return fallback;
}

// Radar cross-sections and heights of aids to navigation without charted values: buoys carry
// passive reflectors (IALA: ~10 m² at X band), beacons are larger structures.
bool point_object_of(const std::string& cls, PointObject& p) {
  if (cls.rfind("BOY", 0) == 0) {
    p.height_m = 3.0;
    p.rcs_m2 = 10.0;
    return true;
  }
  if (cls.rfind("BCN", 0) == 0) {
    p.height_m = 6.0;
    p.rcs_m2 = 20.0;
    return true;
  }
  if (cls == "LITFLT" || cls == "LITVES") {
    p.height_m = 12.0;
    p.rcs_m2 = 1000.0;
    return true;
  }
  if (cls == "LIGHTS") {
    p.height_m = 8.0;
    p.rcs_m2 = 10.0;
    return true;
  }
  if (cls == "PILPNT") {
    p.height_m = 3.0;
    p.rcs_m2 = 2.0;
    return true;
  }
  if (cls == "PYLONS" || cls == "OFSPLF") {
    p.height_m = 15.0;
    p.rcs_m2 = 500.0;
    return true;
  }
  return false;  // topmarks, day marks, fog signals sit on another object; racons answer, not echo
}

}  // namespace

RadarWorld load_radar_world(const std::string& world_file, const WorldOptions& options) {
  const json w = world::read_world_file(world_file);
  RadarWorld world;
  world.land_height_m = options.land_height_m;
  world.max_height_m = options.land_height_m;

  // Bounding box of land: land edges along it are the chart limit, not a coast.
  double min_x = std::numeric_limits<double>::max(), min_y = min_x, max_x = -min_x, max_y = -min_x;
  std::vector<std::vector<std::vector<double>>> land;
  try {
    for (const auto& f : w.at("features")) {
      const json& props = f.at("properties");
      const std::string layer = props.value("layer", "");
      const std::string cls = props.value("class", "");
      const json& g = f.at("geometry");
      std::vector<std::vector<std::vector<double>>> rings, lines;
      if (layer == "land") {
        collect(g, rings, lines);
        for (auto& r : rings) {
          for (const auto& p : r) {
            min_x = std::min(min_x, p[0]);
            max_x = std::max(max_x, p[0]);
            min_y = std::min(min_y, p[1]);
            max_y = std::max(max_y, p[1]);
          }
          land.push_back(std::move(r));
        }
      } else if (layer == "shoreline_construction" || layer == "bridge") {
        collect(g, rings, lines);
        const bool bridge = layer == "bridge";
        const double clearance = number_or(props, "VERCLR", options.default_bridge_clearance_m);
        const double top = bridge ? clearance + options.bridge_deck_thickness_m
                                  : number_or(props, "HEIGHT", options.shore_construction_height_m);
        for (auto* set : {&rings, &lines}) {
          for (const auto& l : *set) {
            for (std::size_t i = 0; i + 1 < l.size(); ++i) {
              if (l[i] == l[i + 1]) continue;
              world.add_wall({l[i][0], l[i][1], l[i + 1][0], l[i + 1][1], top,
                              bridge ? WallKind::kBridge : WallKind::kShoreConstruction, true,
                              !bridge, !bridge});
            }
          }
        }
      } else if (layer == "aid" || layer == "hazard") {
        PointObject p;
        if (!point_object_of(cls, p)) continue;
        if (g.at("type") != "Point") continue;
        const json& c = g.at("coordinates");
        p.x_m = c.at(0).get<double>();
        p.y_m = c.at(1).get<double>();
        p.height_m = number_or(props, "HEIGHT", p.height_m);
        p.kind = cls;
        world.add_point(p);
      }
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(world_file + ": unexpected feature layout: " + e.what());
  }
  const double tol_m = 5.0;
  auto on_limit = [&](const std::vector<double>& a, const std::vector<double>& b) {
    auto near = [&](double v, double lim) { return std::fabs(v - lim) < tol_m; };
    return (near(a[0], min_x) && near(b[0], min_x)) || (near(a[0], max_x) && near(b[0], max_x)) ||
           (near(a[1], min_y) && near(b[1], min_y)) || (near(a[1], max_y) && near(b[1], max_y));
  };
  for (const auto& ring : land) {
    if (ring.size() < 3) continue;
    world.land_rings.push_back(ring);
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      if (ring[i] == ring[i + 1]) continue;
      // A chart-limit edge is where the data ends, not a coast: no echo, no shadow.
      const bool coast = !on_limit(ring[i], ring[i + 1]);
      world.add_wall({ring[i][0], ring[i][1], ring[i + 1][0], ring[i + 1][1], world.land_height_m,
                      WallKind::kLand, coast, false, coast});
    }
  }
  return world;
}

}  // namespace vw::radar

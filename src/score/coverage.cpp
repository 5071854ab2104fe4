#include "score/coverage.h"

#include <fstream>
#include <stdexcept>

namespace vw::score {
namespace {

constexpr double kRadarModelDefaultRangeM = 10000.0;  // radar/radar_parameters.h
constexpr double kAisDefaultRangeKm = 74.0;           // ais/ais_config.h

double range_of(const nlohmann::json& unit, double fallback) {
  const auto p = unit.find("parameters");
  if (p != unit.end() && p->is_object() && p->contains("max_range_m") &&
      (*p)["max_range_m"].is_number())
    return (*p)["max_range_m"].get<double>();
  return fallback;
}

void add_polygon(const nlohmann::json& rings, const std::string& name, const std::string& file,
                 const std::string& where, std::vector<NamedArea>& out) {
  if (!rings.is_array() || rings.empty() || !rings[0].is_array() || rings[0].size() < 3)
    throw std::runtime_error(file + ": " + where +
                             ": a polygon needs an outer ring of at least 3 [lon, lat] positions");
  NamedArea a;
  a.name = name;
  for (const auto& pos : rings[0]) {
    if (!pos.is_array() || pos.size() < 2 || !pos[0].is_number() || !pos[1].is_number())
      throw std::runtime_error(file + ": " + where + ": a position is not [lon, lat]");
    a.ring.push_back({pos[0].get<double>(), pos[1].get<double>()});
  }
  out.push_back(std::move(a));
}

void add_geometry(const nlohmann::json& g, const std::string& name, const std::string& file,
                  const std::string& where, std::vector<NamedArea>& out) {
  const std::string type = g.value("type", "");
  if (type == "Polygon") {
    add_polygon(g.value("coordinates", nlohmann::json()), name, file, where + "/coordinates", out);
  } else if (type == "MultiPolygon") {
    const auto& polys = g.value("coordinates", nlohmann::json::array());
    for (std::size_t k = 0; k < polys.size(); ++k)
      add_polygon(polys[k], name + (polys.size() > 1 ? "_" + std::to_string(k + 1) : ""), file,
                  where + "/coordinates/" + std::to_string(k), out);
  } else {
    throw std::runtime_error(file + ": " + where + "/type: '" + type +
                             "' is not a Polygon or MultiPolygon");
  }
}

}  // namespace

std::vector<CoverageCircle> radar_range_circles(const nlohmann::json& radar,
                                                const std::string& file) {
  std::vector<CoverageCircle> out;
  if (!radar.is_object()) return out;
  const auto defaults = radar.value("defaults", nlohmann::json::object());
  const double default_range =
      defaults.contains("max_range_m") && defaults["max_range_m"].is_number()
          ? defaults["max_range_m"].get<double>()
          : kRadarModelDefaultRangeM;
  const auto sites = radar.value("sites", nlohmann::json::array());
  for (std::size_t k = 0; k < sites.size(); ++k) {
    const auto& s = sites[k];
    if (!s.contains("lat_deg") || !s.contains("lon_deg") || !s["lat_deg"].is_number() ||
        !s["lon_deg"].is_number())
      throw std::runtime_error(file + ": /radar/sites/" + std::to_string(k) +
                               ": a radar site needs lat_deg and lon_deg for its coverage");
    out.push_back({s.value("id", "site" + std::to_string(k + 1)), "", s["lat_deg"].get<double>(),
                   s["lon_deg"].get<double>(), range_of(s, default_range)});
  }
  const auto vessels = radar.value("vessels", nlohmann::json::array());
  for (std::size_t k = 0; k < vessels.size(); ++k) {
    const auto& v = vessels[k];
    const std::string id = v.value("vessel_id", "");
    if (id.empty())
      throw std::runtime_error(file + ": /radar/vessels/" + std::to_string(k) +
                               "/vessel_id: a ship radar needs the vessel that carries it");
    out.push_back({"ship radar " + id, id, 0.0, 0.0, range_of(v, default_range)});
  }
  return out;
}

std::vector<CoverageCircle> ais_receiver_circles(const nlohmann::json& stations,
                                                 const std::string& file) {
  std::vector<CoverageCircle> out;
  if (!stations.is_object()) return out;
  for (const auto& [name, s] : stations.items()) {
    if (!s.is_object() || !s.contains("ais") || !s["ais"].is_object()) continue;
    const auto& ais = s["ais"];
    if (!ais.value("receiver", true)) continue;
    const auto pos = s.value("position", nlohmann::json::object());
    if (!pos.contains("lat_deg") || !pos.contains("lon_deg") || !pos["lat_deg"].is_number() ||
        !pos["lon_deg"].is_number())
      throw std::runtime_error(file + ": /shore_stations/" + name +
                               "/position: an AIS receiver needs lat_deg and lon_deg");
    const double range_km = ais.contains("max_range_km") && ais["max_range_km"].is_number()
                                ? ais["max_range_km"].get<double>()
                                : kAisDefaultRangeKm;
    out.push_back({"AIS receiver " + name, "", pos["lat_deg"].get<double>(),
                   pos["lon_deg"].get<double>(), range_km * 1000.0});
  }
  return out;
}

std::vector<NamedArea> read_area_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the area file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
  std::vector<NamedArea> out;
  const std::string type = j.value("type", "");
  auto feature = [&](const nlohmann::json& f, const std::string& where, std::size_t k) {
    const auto props = f.value("properties", nlohmann::json::object());
    const std::string name =
        props.is_object() && props.contains("name") && props["name"].is_string()
            ? props["name"].get<std::string>()
            : "area" + std::to_string(k + 1);
    add_geometry(f.value("geometry", nlohmann::json::object()), name, path, where + "/geometry",
                 out);
  };
  if (type == "FeatureCollection") {
    const auto features = j.value("features", nlohmann::json::array());
    for (std::size_t k = 0; k < features.size(); ++k)
      feature(features[k], "/features/" + std::to_string(k), k);
  } else if (type == "Feature") {
    feature(j, "", 0);
  } else {
    add_geometry(j, "area1", path, "", out);
  }
  if (out.empty()) throw std::runtime_error(path + ": /features: no polygon");
  return out;
}

bool inside_ring(const std::vector<std::array<double, 2>>& ring, double x, double y) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const double xi = ring[i][0], yi = ring[i][1], xj = ring[j][0], yj = ring[j][1];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

}  // namespace vw::score

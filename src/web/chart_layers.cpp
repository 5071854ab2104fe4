#include "web/chart_layers.h"

#include <cpl_minixml.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "world/world_file.h"

namespace vw::web {
namespace {

// Degrees to 1e-7 (about 1 cm): enough for the page, a third of the text.
double rounded_deg(double deg) { return std::round(deg * 1e7) / 1e7; }

nlohmann::json lon_lat(const core::NetGeoreference& geo, double x_m, double y_m) {
  const core::GeoPoint g = geo.to_geo({x_m, y_m});
  return nlohmann::json::array({rounded_deg(g.lon_deg), rounded_deg(g.lat_deg)});
}

// GeoJSON coordinates at any depth: a position is an array whose first element is a number.
nlohmann::json to_lon_lat(const nlohmann::json& coordinates, const core::NetGeoreference& geo) {
  if (coordinates.is_array() && coordinates.size() >= 2 && coordinates[0].is_number())
    return lon_lat(geo, coordinates[0].get<double>(), coordinates[1].get<double>());
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : coordinates) out.push_back(to_lon_lat(c, geo));
  return out;
}

nlohmann::json geometry_to_lon_lat(const nlohmann::json& geometry,
                                   const core::NetGeoreference& geo) {
  nlohmann::json out = geometry;
  if (geometry.contains("coordinates"))
    out["coordinates"] = to_lon_lat(geometry["coordinates"], geo);
  if (geometry.contains("geometries")) {
    out["geometries"] = nlohmann::json::array();
    for (const auto& g : geometry["geometries"])
      out["geometries"].push_back(geometry_to_lon_lat(g, geo));
  }
  return out;
}

struct XmlDeleter {
  void operator()(CPLXMLNode* node) const { CPLDestroyXMLNode(node); }
};

// "x1,y1 x2,y2 ..." of a SUMO shape attribute.
nlohmann::json shape_to_lon_lat(const char* shape, const core::NetGeoreference& geo) {
  nlohmann::json line = nlohmann::json::array();
  std::istringstream points(shape);
  std::string point;
  while (points >> point) {
    const auto comma = point.find(',');
    if (comma == std::string::npos) continue;
    line.push_back(
        lon_lat(geo, std::stod(point.substr(0, comma)), std::stod(point.substr(comma + 1))));
  }
  return line;
}

}  // namespace

std::string world_geojson(const std::string& world_file, const core::NetGeoreference& geo) {
  const nlohmann::json world = world::read_world_file(world_file);
  nlohmann::json features = nlohmann::json::array();
  for (const auto& f : world["features"]) {
    if (!f.contains("geometry") || f["geometry"].is_null()) continue;
    features.push_back({{"type", "Feature"},
                        {"properties", f.value("properties", nlohmann::json::object())},
                        {"geometry", geometry_to_lon_lat(f["geometry"], geo)}});
  }
  return nlohmann::json{{"type", "FeatureCollection"}, {"features", features}}.dump();
}

std::string net_geojson(const std::string& net_file, const core::NetGeoreference& geo) {
  const std::unique_ptr<CPLXMLNode, XmlDeleter> root(CPLParseXMLFile(net_file.c_str()));
  const CPLXMLNode* net = root ? CPLGetXMLNode(root.get(), "=net") : nullptr;
  if (!net) throw std::runtime_error(net_file + ": not a SUMO network (no <net> element)");
  nlohmann::json features = nlohmann::json::array();
  for (const CPLXMLNode* edge = net->psChild; edge; edge = edge->psNext) {
    if (edge->eType != CXT_Element || std::string(edge->pszValue) != "edge") continue;
    if (std::string(CPLGetXMLValue(edge, "function", "")) == "internal") continue;
    for (const CPLXMLNode* lane = edge->psChild; lane; lane = lane->psNext) {
      if (lane->eType != CXT_Element || std::string(lane->pszValue) != "lane") continue;
      features.push_back(
          {{"type", "Feature"},
           {"properties",
            {{"layer", "sumo_lane"},
             {"edge", CPLGetXMLValue(edge, "id", "")},
             {"lane", CPLGetXMLValue(lane, "id", "")},
             {"width_m", std::stod(CPLGetXMLValue(lane, "width", "3.2"))}}},
           {"geometry",
            {{"type", "LineString"},
             {"coordinates", shape_to_lon_lat(CPLGetXMLValue(lane, "shape", ""), geo)}}}});
    }
  }
  return nlohmann::json{{"type", "FeatureCollection"}, {"features", features}}.dump();
}

std::string empty_geojson() {
  return nlohmann::json{{"type", "FeatureCollection"}, {"features", nlohmann::json::array()}}
      .dump();
}

}  // namespace vw::web

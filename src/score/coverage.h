#pragma once
// Which truths count: the coverage of the sensors that fed the system under test. A truth
// counts at a time step when it lies inside one of the circles (none given: everywhere) and
// inside one of the limiting areas (none given: everywhere). Report areas only split the tables.
#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vw::score {

struct CoverageCircle {
  std::string name;
  std::string vessel_id;  // non-empty: centred on that vessel's truth position (a ship radar)
  double lat_deg = 0.0, lon_deg = 0.0;  // fixed centre (network x/y in runs without geo-reference)
  double radius_m = 0.0;
};

struct NamedArea {
  std::string name;
  std::vector<std::array<double, 2>> ring;  // [lon, lat] (GeoJSON order) or [x_m, y_m]
};

struct CoverageSpec {
  std::string description = "all";  // "all", "radar", "area", "radar+area", "radar:ID,…"
  std::vector<CoverageCircle> circles;
  // When set, replaces the circles: whether point i of truth step k is covered by the chosen
  // sensors (sensor_coverage.h).
  std::function<bool(std::size_t step, std::size_t point)> sensors;
  std::vector<NamedArea> limit_areas;
  std::vector<NamedArea> report_areas;
};

// The range circles of the scenario's radar sites and ship radars (its "radar" object, with
// the defaults' max_range_m and the radar model's 10 km when none is given). Throws
// std::runtime_error naming the file and JSON path on a site without a position.
std::vector<CoverageCircle> radar_range_circles(const nlohmann::json& radar,
                                                const std::string& file);

// The VHF range circles (max_range_km, default 74) of the scenario's shore stations with an AIS
// receiver (its "shore_stations" object).
std::vector<CoverageCircle> ais_receiver_circles(const nlohmann::json& shore_stations,
                                                 const std::string& file);

// Polygons of a GeoJSON file (FeatureCollection, Feature, Polygon or MultiPolygon; outer rings
// only), named by properties.name or "area<k>". Throws std::runtime_error naming the file and
// JSON path when it holds none.
std::vector<NamedArea> read_area_file(const std::string& path);

// Even-odd rule.
bool inside_ring(const std::vector<std::array<double, 2>>& ring_xy, double x, double y);

}  // namespace vw::score

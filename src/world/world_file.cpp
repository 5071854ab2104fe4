#include "world/world_file.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace vw::world {

nlohmann::json read_world_file(const std::string& world_file) {
  std::ifstream in(world_file);
  if (!in) throw std::runtime_error(world_file + ": cannot open the world file");
  nlohmann::json w;
  try {
    w = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(world_file + ": not JSON: " + e.what());
  }
  const bool ok = w.is_object() && w.contains("vw_world") && w.at("vw_world").is_object() &&
                  w.at("vw_world").value("format", "") == "vw-world-geojson" &&
                  w.contains("features") && w.at("features").is_array();
  if (!ok)
    throw std::runtime_error(world_file + ": not a vw-world-geojson file (written by enc2sumo)");
  return w;
}

std::vector<std::vector<core::NetPoint>> polylines_of(const nlohmann::json& geometry) {
  std::vector<std::vector<core::NetPoint>> out;
  auto line_of = [](const nlohmann::json& points) {
    std::vector<core::NetPoint> line;
    for (const auto& p : points) line.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    return line;
  };
  const std::string type = geometry.value("type", "");
  if (type == "Polygon" || type == "MultiLineString") {
    for (const auto& r : geometry.at("coordinates")) out.push_back(line_of(r));
  } else if (type == "MultiPolygon") {
    for (const auto& polygon : geometry.at("coordinates")) {
      for (const auto& r : polygon) out.push_back(line_of(r));
    }
  } else if (type == "LineString") {
    out.push_back(line_of(geometry.at("coordinates")));
  } else if (type == "GeometryCollection") {
    for (const auto& part : geometry.at("geometries")) {
      for (auto& l : polylines_of(part)) out.push_back(std::move(l));
    }
  }
  return out;
}

std::vector<ShoreSegment> shore_segments(const nlohmann::json& world) {
  static constexpr std::array<std::string_view, 10> kShoreClasses = {
      "LNDARE", "COALNE", "SLCONS", "DYKCON", "DAMCON",
      "GATCON", "PONTON", "FLODOC", "HULKES", "CAUSWY"};
  std::vector<ShoreSegment> out;
  for (const auto& f : world.at("features")) {
    if (!f.contains("geometry") || f.at("geometry").is_null()) continue;
    const std::string cls = f.contains("properties") ? f.at("properties").value("class", "") : "";
    if (std::find(kShoreClasses.begin(), kShoreClasses.end(), cls) == kShoreClasses.end()) continue;
    for (const auto& line : polylines_of(f.at("geometry"))) {
      for (std::size_t k = 0; k + 1 < line.size(); ++k) {
        if (line[k].x_m != line[k + 1].x_m || line[k].y_m != line[k + 1].y_m)
          out.emplace_back(line[k], line[k + 1]);
      }
    }
  }
  return out;
}

}  // namespace vw::world

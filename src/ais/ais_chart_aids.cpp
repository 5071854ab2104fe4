#include "ais/ais_chart_aids.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/config_error.h"
#include "protocols/ais_bits.h"

namespace vw::ais {

int aid_type_of_buoy(const std::string& c, int category) {
  if (c == "BOYLAT" && category >= 1 && category <= 4) return 23 + category;
  if (c == "BOYCAR" && category >= 1 && category <= 4) return 19 + category;
  if (c == "BOYISD") return 28;
  if (c == "BOYSAW") return 29;
  if (c == "BOYSPP") return 30;
  return 0;
}

std::vector<AidToNavigationConfig> read_chart_aids(const ChartAidsConfig& config,
                                                   const core::NetGeoreference& georeference,
                                                   const std::string& scenario_file) {
  const std::string path = "/ais/chart_aids/world_file";
  std::ifstream in(config.world_file);
  nlohmann::json world;
  try {
    in >> world;
  } catch (const std::exception& e) {
    throw core::ConfigError(scenario_file, path, config.world_file + " is not JSON: " + e.what());
  }
  if (!world.contains("features") || !world["features"].is_array()) {
    throw core::ConfigError(scenario_file, path, config.world_file + " has no \"features\" array",
                            "give the .world.json that enc2sumo writes");
  }
  std::vector<AidToNavigationConfig> aids;
  for (const auto& f : world["features"]) {
    if (static_cast<int>(aids.size()) >= config.max_count) break;
    const auto& p = f.value("properties", nlohmann::json::object());
    const std::string cls = p.value("class", "");
    if (p.value("layer", "") != "aid" || cls.rfind("BOY", 0) != 0) continue;
    const auto& g = f.value("geometry", nlohmann::json::object());
    if (g.value("type", "") != "Point" || !g["coordinates"].is_array() ||
        g["coordinates"].size() < 2)
      continue;
    AidToNavigationConfig aid;
    aid.mmsi = config.first_mmsi + static_cast<std::uint32_t>(aids.size());
    const int category = static_cast<int>(p.value(cls == "BOYCAR" ? "CATCAM" : "CATLAM", 0.0));
    aid.aid_type = aid_type_of_buoy(cls, category);
    std::string name = p.contains("OBJNAM") && p["OBJNAM"].is_string()
                           ? p["OBJNAM"].get<std::string>()
                           : cls + " " + std::to_string(aids.size() + 1);
    for (char& c : name) {
      if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 32);
      if (!protocols::ais::sixbit_text_code(c)) c = ' ';
    }
    aid.name = name.substr(0, 34);
    aid.position =
        georeference.to_geo({g["coordinates"][0].get<double>(), g["coordinates"][1].get<double>()});
    aid.antenna_height_m = config.antenna_height_m;
    aids.push_back(aid);
  }
  return aids;
}

}  // namespace vw::ais

#include "world/world_file.h"

#include <fstream>
#include <stdexcept>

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
                  w.at("vw_world").value("format", "") == "vw-world-geojson" && w.contains("features") &&
                  w.at("features").is_array();
  if (!ok) throw std::runtime_error(world_file + ": not a vw-world-geojson file (written by enc2sumo)");
  return w;
}

}  // namespace vw::world

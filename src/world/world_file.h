#pragma once
// Reading an enc2sumo world file (DIR/NAME.world.json, format: docs/enc2sumo.md): GeoJSON in the
// SUMO network frame with a "vw_world" header. One reader so every consumer (chart depth, radar)
// gives the same errors.
#include <nlohmann/json.hpp>
#include <string>

namespace vw::world {

// The parsed file. Throws std::runtime_error naming the file when it cannot be opened, is not
// JSON, or is not a vw-world-geojson file with a "features" array.
nlohmann::json read_world_file(const std::string& world_file);

}  // namespace vw::world

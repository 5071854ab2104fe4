#pragma once
// Reading an enc2sumo world file (DIR/NAME.world.json, format: docs/enc2sumo.md): GeoJSON in the
// SUMO network frame with a "vw_world" header. One reader so every consumer (chart depth, radar)
// gives the same errors.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/geodesy.h"

namespace vw::world {

// The parsed file. Throws std::runtime_error naming the file when it cannot be opened, is not
// JSON, or is not a vw-world-geojson file with a "features" array.
nlohmann::json read_world_file(const std::string& world_file);

// The vertex lists of a GeoJSON geometry: every ring of a (Multi)Polygon, every line of a
// (Multi)LineString, recursively through GeometryCollections; points give nothing.
std::vector<std::vector<core::NetPoint>> polylines_of(const nlohmann::json& geometry);

// What a ship's distance meters range against: the edges of land areas, coastlines, shoreline
// constructions (quays, piers, walls), dykes, dams, gates, pontoons, floating docks and hulks.
using ShoreSegment = std::pair<core::NetPoint, core::NetPoint>;
std::vector<ShoreSegment> shore_segments(const nlohmann::json& world);

}  // namespace vw::world

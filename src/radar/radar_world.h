#pragma once
// The static world as a radar sees it, in the SUMO network frame (x east, y north, metres):
// vertical walls (land edges extruded to a height, shore constructions, bridges) and small point
// objects (buoys, beacons, lights, piles) with a radar cross-section. Read from enc2sumo's
// NAME.world.json (format: docs/enc2sumo.md) or built by hand (tests, synthetic coasts).
#include <cstdint>
#include <string>
#include <vector>

namespace vw::radar {

enum class WallKind : std::uint8_t { kLand, kShoreConstruction, kBridge };

struct Wall {
  double x0_m = 0, y0_m = 0, x1_m = 0, y1_m = 0;
  double top_m = 0;  // height of the top above the water
  WallKind kind = WallKind::kLand;
  bool reflective = true;  // false: a chart-limit edge of a land polygon (no echo, toggles land)
  bool smooth = false;     // mirror-like (sea walls, quays): specular echo and multipath
  bool occludes = true;    // bridges have water under the deck: no shadow
};

struct PointObject {
  double x_m = 0, y_m = 0;
  double height_m = 3;
  double rcs_m2 = 10;
  std::string kind;  // S-57 class (BOYLAT, BCNCAR, LIGHTS, PILPNT, ...)
};

struct WorldOptions {
  double land_height_m = 10.0;  // trees and buildings on land without heights in the chart
  double shore_construction_height_m = 3.0;
  double bridge_deck_thickness_m = 4.0;
  double default_bridge_clearance_m = 20.0;
};

struct RadarWorld {
  std::vector<Wall> walls;
  std::vector<PointObject> points;
  std::vector<std::vector<std::vector<double>>>
      land_rings;  // [ring][vertex] = {x, y}, for pictures
  double land_height_m = 10.0;
  double max_height_m = 10.0;  // tallest wall or object: rays stop once nothing can be seen behind

  // Closed polygon ring (x,y pairs) of land; edges become land walls.
  void add_land_polygon(const std::vector<std::vector<double>>& ring, bool reflective = true);
  void add_wall(const Wall& w);
  void add_point(const PointObject& p);
};

// Reads a vw-world-geojson file. Throws std::runtime_error naming the file on a format error.
RadarWorld load_radar_world(const std::string& world_file, const WorldOptions& options = {});

}  // namespace vw::radar

#pragma once
// Charted depth at a point, from the depth areas of an enc2sumo world file
// (DIR/NAME.world.json, GeoJSON in the SUMO network frame, format: docs/enc2sumo.md).
//
// S-57 depth areas (DEPARE) and dredged areas (DRGARE) carry DRVAL1 and DRVAL2: the shallowest
// and the deepest depth of the area's depth range, in metres below the chart datum (≈ the lowest
// water level; the water line of a vessel sits at or above it). DRVAL1 is what a navigator must
// expect anywhere in the area, so it is "the" charted depth here. A negative DRVAL1 is a drying
// height: the area falls dry that many metres above the datum (intertidal flats, -0.4 on
// US4MD81M). Land areas (LNDARE) have no depth: they are dry.
//
// Loaded once; queries are bucketed by horizontal strips (only the edges of polygons crossing the
// strip of the point are tested): 0.4–0.5 µs a query on the Chesapeake cell, 0.2 s to load
// (tests/bench/chart_depth_bench.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesy.h"

namespace vw::world {

enum class ChartAreaKind : std::uint8_t {
  kUncharted,    // outside every depth and land area (off the chart, or a gap in the data)
  kDepthArea,    // DEPARE
  kDredgedArea,  // DRGARE (maintained channel)
  kLand,         // LNDARE
};

// What the chart says at a point.
struct ChartAreaAt {
  ChartAreaKind kind = ChartAreaKind::kUncharted;
  double drval1_m = 0.0;  // depth areas only: shallowest depth below datum (< 0: drying height)
  double drval2_m = 0.0;  // depth areas only: deepest depth below datum (= drval1 when uncharted)
};

class ChartDepth {
 public:
  // Reads the depth and land areas of a world file. Throws std::runtime_error naming the file
  // when it cannot be read, is not a vw-world-geojson file, or holds no depth area.
  explicit ChartDepth(const std::string& world_file);

  // Charted depth DRVAL1 in metres below the chart datum; negative where the area dries;
  // nullopt on land and where the chart has no depth area.
  std::optional<double> depth_m(core::NetPoint p) const;

  // The area under a point. Where areas overlap (chart data are not always clean) land wins,
  // then dredged areas, then the shallowest depth area: the answer is never deeper than a chart.
  ChartAreaAt area_at(core::NetPoint p) const;

  std::size_t depth_area_count() const { return depth_area_count_; }
  std::size_t land_area_count() const { return land_area_count_; }
  const std::string& world_file() const { return world_file_; }

 private:
  struct Area {
    ChartAreaKind kind;
    double drval1_m;
    double drval2_m;
  };
  struct Edge {
    double x0_m, y0_m, x1_m, y1_m;
  };
  // The part of one area's boundary that crosses one strip.
  struct StripPolygon {
    std::uint32_t area;
    double min_x_m, max_x_m;
    std::uint32_t first_edge, edge_count;
  };
  void add_area(const Area& area, const std::vector<std::vector<Edge>>& rings);
  bool inside(const StripPolygon& s, core::NetPoint p) const;

  std::string world_file_;
  std::vector<Area> areas_;
  std::vector<Edge> edges_;
  std::vector<std::vector<StripPolygon>> strips_;
  double min_y_m_ = 0.0;
  double strip_height_m_ = 50.0;
  std::size_t depth_area_count_ = 0;
  std::size_t land_area_count_ = 0;
};

}  // namespace vw::world

#pragma once
// The waterway network built from a chart set: nodes and two-way links in the chart set's UTM
// frame. Which structure is used depends on what the chart has (see Structure).
#include <optional>
#include <string>
#include <vector>

#include "enc2sumo/chart.h"

namespace vw::converters {

struct XY {
  double x = 0.0;  // UTM easting, metres
  double y = 0.0;  // UTM northing, metres
};

struct NetworkOptions {
  double draft_m = 2.0;  // water shallower than this (DRVAL1) is not navigable
  // Draughts of the deep-draught classes: each gets a connected network of its own in water at
  // least core::depth_needed_m(draught) deep, joined to the shallower ones (docs/enc2sumo.md).
  std::vector<double> deep_drafts_m;
  double speed_mps = 8.0;            // lane speed limit written to SUMO
  double max_lane_width_m = 50.0;    // SUMO lane width cap: lane = water width / 4, capped
  double grid_spacing_m = 0.0;       // 0: automatic (chart extent / max_grid_nodes)
  double min_grid_spacing_m = 40.0;  // automatic spacing never goes below this
  int max_grid_nodes = 50000;        // automatic spacing keeps the grid below this
  double hazard_radius_m = 30.0;     // point obstructions/wrecks/rocks are avoided by this much
  double safety_margin_m = 10.0;     // links stay this far inside navigable water
  int coverage_terminals = 8;        // extra far-apart terminals to cover open water
  double max_detour = 1.5;           // add a second way where the network's is this much longer
  // Corners of a link's shape become arcs of this radius where the water leaves room (0: kept):
  // the largest sailable radius of the library's hulls with a margin (docs/enc2sumo.md).
  double corner_radius_m = 400.0;
  // The two directions of a link are laid side by side with this gap between their lanes, as a
  // fraction of the lane width (less where the water is narrow).
  double lane_gap_fraction = 0.5;
  // Junctions are drawn with turns of this radius, less where their links' water is narrower
  // (0: netconvert's default).
  double junction_radius_m = 300.0;
};

// The water one vessel class is laid in: DRVAL1 >= depth_m, land and hazards removed.
struct DepthClass {
  double draft_m = 0.0;  // the class draught (the shallow class: options.draft_m)
  double depth_m = 0.0;  // least charted depth of its water
  GeometryPtr water;
};

enum class Structure { kWaterwayAxis, kTracksAndFairways, kOpenWater };
const char* to_string(Structure s);

struct NetNode {
  std::string id;
  XY p;
  std::string kind;  // "axis", "terminal:<class>", "junction"
  // netconvert's turning radius for the junction (its node `radius`): turns through it are
  // drawn as curves that wide, where the water around its links leaves room.
  double junction_radius_m = 0.0;
};

// One two-way link; the writer emits it as edge `id` (from->to) and `-id` (to->from).
struct NetLink {
  std::string id;
  size_t from = 0, to = 0;
  std::vector<XY> shape;  // from node ... to node
  std::string name;
  std::string structure;       // "wtwaxs", "fairway", "track", "open_water"
  double water_width_m = 0.0;  // width of navigable water around the link (2 x clearance)
  double lane_width_m = 0.0;   // SUMO lane width
  // Each direction's shape lies this far to its starboard side of the link line (half the gap
  // between the two lanes); netconvert lays the lane to the right of that shape.
  double half_gap_m = 0.0;
  // A traffic separation lane: only the direction with its traffic is written (one way).
  bool one_way = false;
  double laid_depth_m = 0.0;  // depth of the class water the link was laid in
  // Least charted depth under the strip both lanes cover: DRVAL1 of the depth areas, VALSOU of
  // the obstructions, wrecks and rocks in it.
  std::optional<double> least_depth_m;
  std::optional<double> bridge_verclr_m, bridge_horclr_m, overhead_verclr_m;
  // Least height over the lanes: VERCLR of fixed bridges and overhead lines, VERCOP (open) of
  // opening bridges; nullopt when nothing with a known clearance spans them.
  std::optional<double> vertical_clearance_m;
  std::string bridge;                    // bridge names, ";"-separated
  std::optional<double> km_from, km_to;  // river km at the from/to end (waterway axis)
  std::string lock;                      // lock basin name when the link runs through one
  std::optional<double> tss_orient_deg;  // ORIENT of the TSS lane part (TSSLPT) it runs through
  double length_m() const;
};

struct Network {
  Structure structure = Structure::kOpenWater;
  std::vector<NetNode> nodes;
  std::vector<NetLink> links;
  double grid_spacing_m = 0.0;  // 0 for the axis network
  size_t terminals = 0;
  std::vector<std::string> warnings;
};

// The angle between a direction (its shape, first to last point) and a traffic separation
// lane's ORIENT, 0..180 degrees; it runs with the traffic when that is at most 90.
double angle_to_tss_deg(const std::vector<XY>& shape, double orient_deg);
bool follows_tss(const std::vector<XY>& shape, double orient_deg);

// Navigable water at the draft: union of DEPARE/DRGARE with DRVAL1 >= draft minus land,
// shoreline constructions and dangerous obstructions. Throws ChartError naming the charts when
// there is none.
GeometryPtr navigable_water(const ChartSet& charts, const NetworkOptions& options);

// The water of every class, the shallow one (options.draft_m) first, then the deep-draught
// classes by increasing depth. Throws ChartError naming the class that finds no water.
std::vector<DepthClass> depth_classes(const ChartSet& charts, const NetworkOptions& options);

// `classes` as depth_classes gives them; the first one's water is the network's.
Network build_network(const ChartSet& charts, const std::vector<DepthClass>& classes,
                      const NetworkOptions& options);

}  // namespace vw::converters

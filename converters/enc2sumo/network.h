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
  double laid_depth_m = 0.0;   // depth of the class water the link was laid in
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

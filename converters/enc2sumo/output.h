#pragma once
// Writers: SUMO plain XML (nodes, edges in lon/lat), netconvert as a child process, the world
// geometry (GeoJSON in the network frame) and the PNG picture.
#include <string>

#include "enc2sumo/chart.h"
#include "enc2sumo/network.h"

namespace vw::converters {

void write_plain_xml(const ChartSet& charts, const Network& net, const NetworkOptions& options,
                     const std::string& nod_file, const std::string& edg_file);

// Runs netconvert on the plain XML; throws std::runtime_error with the tail of its log on failure.
// The net's projection is checked against the chart set's UTM zone.
// `turn_anywhere`: turnarounds at every node, also where a node only joins two links (netconvert
// leaves those out by default); nets with depth classes need them, since a class's network can
// end at a node that shallower links continue.
void run_netconvert(const ChartSet& charts, const std::string& nod_file,
                    const std::string& edg_file, const std::string& net_file,
                    const std::string& log_file, bool turn_anywhere = false);

// Offset from the chart set's UTM frame to the network frame (net = utm + offset).
struct FrameOffset {
  double dx_m = 0.0, dy_m = 0.0;
};
FrameOffset net_offset_of(const ChartSet& charts, const std::string& net_file);

// One navigable_water feature per depth class (classes as depth_classes gives them).
void write_world(const ChartSet& charts, const std::vector<DepthClass>& classes, const Network& net,
                 const NetworkOptions& options, FrameOffset offset,
                 const std::string& net_file_name, const std::string& world_file);

void render_png(const ChartSet& charts, const OGRGeometry& water, const Network& net,
                const std::string& png_file, int max_px = 1600);

}  // namespace vw::converters

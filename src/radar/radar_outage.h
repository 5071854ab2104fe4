#pragma once
// A radar failure the scenario's events schedule (docs/scenario.md §"Scheduled events",
// "radar_failure"): over [start_s, end_s) the radar sends no video, no plots and no tracks (a
// dead transceiver or a cut cable); the spokes its antenna sweeps meanwhile are lost.
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace vw::radar {

struct RadarOutage {
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
};

// By radar id (a site's or a vessel radar's "id").
using RadarOutages = std::map<std::string, std::vector<RadarOutage>>;

}  // namespace vw::radar

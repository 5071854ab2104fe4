#pragma once
// Aids to navigation from a chart: the buoys of an enc2sumo world file (DIR/NAME.world.json,
// GeoJSON in the SUMO network frame, layer "aid"), each sent as a type 21 by an AIS AtoN
// station on the buoy. The S-57 class and category give the AIS aid type (M.1371-5 Table 74).
#include <string>
#include <vector>

#include "ais/ais_config.h"
#include "core/geodesy.h"

namespace vw::ais {

// S-57 buoy class (+ CATLAM / CATCAM) → AIS aid type: BOYLAT port 24, starboard 25, preferred
// channel to port 26 / starboard 27; BOYCAR north 20, east 21, south 22, west 23; BOYISD 28;
// BOYSAW 29; BOYSPP 30; anything else 0 (not specified).
int aid_type_of_buoy(const std::string& s57_class, int category);

// Throws core::ConfigError (path /ais/chart_aids/world_file) when the file cannot be read.
std::vector<AidToNavigationConfig> read_chart_aids(const ChartAidsConfig& config,
                                                   const core::NetGeoreference& georeference,
                                                   const std::string& scenario_file);

}  // namespace vw::ais

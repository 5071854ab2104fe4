#pragma once
// `vwsim run --web PORT`: the browser station started before the run, with the scenario's chart
// (world file) and SUMO net, its URL printed and its token written to OUT/web_token
// (docs/web-station.md).
#include <memory>
#include <string>

#include "scenario/scenario.h"
#include "web/web_station.h"

namespace vw::app {

// The chart (world file) and the SUMO net of the scenario, as the page draws them; a net without
// georeference gives empty layers and a warning.
void add_chart_layers(const scenario::Scenario& scenario, web::WebStationSettings& settings);

std::unique_ptr<web::WebStation> start_web_station(const scenario::Scenario& scenario, int port,
                                                   const std::string& out_dir, double factor);

// A run that never started (a configuration error) leaves nothing behind: the token file goes,
// and the output folder too when the station created it and it is empty.
void remove_web_token(const std::string& out_dir, bool remove_out_dir);

}  // namespace vw::app

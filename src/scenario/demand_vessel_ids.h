#pragma once
// The vessel ids a scenario's SUMO demand can produce, read from its route files before the run, so
// a section naming a vessel (the AIS own ship, a vessel radar) can be checked at load time.
#include <string>
#include <vector>

namespace vw::scenario {

struct DemandVesselIds {
  std::vector<std::string> vehicles;      // <vehicle id=…>, <trip id=…>
  std::vector<std::string> flows;         // <flow id=…>: SUMO names its vehicles "<id>.<n>"
  std::vector<std::string> unread_files;  // route files that could not be read
  bool could_produce(const std::string& vessel_id) const;
};

// Reads the <vehicle>, <trip> and <flow> ids of the given route files.
DemandVesselIds read_demand_vessel_ids(const std::vector<std::string>& route_files);

// The route files a .sumocfg names (<route-files value="a.rou.xml,b.rou.xml"/>), resolved against
// the folder of the config file.
std::vector<std::string> route_files_of_config(const std::string& sumocfg);

}  // namespace vw::scenario

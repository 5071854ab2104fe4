#pragma once
// What the run shows the browser station at one step: every vessel of the truth at t, as
// truth.csv has it (geographic position, heading from true north), and who has its helm.
#include <memory>
#include <string>
#include <vector>

#include "vessel/vessel_type.h"

namespace vw::web {

struct LiveVessel {
  std::string id;
  std::shared_ptr<const vessel::VesselType> type;  // also what helm orders are checked against
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double heading_deg = 0.0;  // from true north at the vessel
  double speed_mps = 0.0;    // through the water, as truth.csv's speed_mps
  double sog_mps = 0.0;
  double cog_deg = 0.0;
  double rot_degps = 0.0;
  double rudder_deg = 0.0;
  double rpm = 0.0;
  std::string control;  // "pilot", "external" (a client or the page has the helm), "scheduled"
};

struct LivePicture {
  double t_s = 0.0;
  double utc_s = 0.0;
  std::vector<LiveVessel> vessels;  // in id order
  // The pace asked for from the page (filled in by the station, not by the run loop).
  bool paused = false;
  double factor = 0.0;
};

}  // namespace vw::web

#pragma once
// The run's side of the browser station (src/web, docs/web-station.md): the picture of step t
// as truth.csv has it, and the page's helm orders handed to SUMO as the vessel parameters a
// TraCI client sets, so that exchange_traci_orders applies them with the same checks (one order
// path for both).
#include <map>
#include <memory>
#include <string>

#include "core/geodesy.h"
#include "coupling/traffic_backend.h"
#include "scenario/real_time_pacer.h"
#include "scenario/vessel.h"
#include "web/live_picture.h"
#include "web/web_station.h"

namespace vw::scenario {

using VesselsById = std::map<std::string, std::unique_ptr<Vessel>>;

web::LivePicture live_picture_of(const VesselsById& vessels, const core::NetGeoreference* geo,
                                 double t_s, double utc_s);

// Pause, resume and the speed factor asked for from the page: waits while paused, then paces
// from t_s on at the factor asked for.
void follow_web_run_control(web::WebStation& station, RealTimePacer& pacer, double t_s);

// Orders for vessels that left since the page sent them are dropped and counted.
void hand_web_orders_to_sumo(web::WebStation& station, const VesselsById& vessels,
                             coupling::TrafficBackend& backend);

}  // namespace vw::scenario

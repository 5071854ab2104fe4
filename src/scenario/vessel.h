#pragma once
// One vessel under way in a run: its type, route, pilot, true state and the helms that may take
// it over. Owned by the run loop (run_loop.h); the worker thread steps it, the main thread
// hands it to SUMO.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/true_north_cache.h"
#include "pilot/external_helm.h"
#include "pilot/route_path.h"
#include "pilot/route_pilot.h"
#include "scenario/grounding_check.h"
#include "vessel/vessel_state.h"
#include "vessel/vessel_type.h"

namespace vw::scenario {

struct Vessel {
  // A vessel of `type` that departs at `depart_s`: no route yet, its pilot and helm for the type.
  Vessel(std::string vessel_id, std::shared_ptr<const vessel::VesselType> vessel_type,
         double depart_time_s)
      : id(std::move(vessel_id)),
        type(std::move(vessel_type)),
        pilot(*type),
        depart_s(depart_time_s),
        client_helm(*type) {}

  std::string id;
  std::shared_ptr<const vessel::VesselType> type;
  pilot::RoutePath path;
  pilot::RoutePilot pilot;
  vessel::VesselState state;
  pilot::PilotOutput last;
  double depart_s = 0.0;
  double waiting_s = 0.0;
  // Orders of an external client (a TraCI client today), when it took the vessel over.
  pilot::ExternalHelm client_helm;
  // The helm the vessel obeys this step, chosen once before the models run (one order path:
  // a scheduled take-over, else the client's helm, else null for the pilot).
  const pilot::ExternalHelm* helm_in_command = nullptr;
  // γ at the vessel, for its helms' true heading set points and the published true heading.
  core::TrueNorthCache true_north;
  std::vector<std::pair<std::string, int>> route_edges;  // (edge, lane) in route order
  std::vector<double> edge_lengths_m;
  double dwell_s = 0.0;                // moored this long at the route's end before leaving
  std::optional<double> moored_at_s;   // when it made fast at the end of its route
  std::optional<GroundingAt> aground;  // this step (set by the model's thread)
  bool was_aground = false;            // last step (main thread): a grounding counts once
  // Its last hand-over to SUMO left it well inside its lane, away from its route's end: SUMO's
  // own step may carry it (coupling/hand_over_rule.h). SUMO inserts departures on their lane.
  bool handed_on_lane = true;

  // The pilot steers again after a hand-back: it finds where on its route the vessel now is.
  void return_to_pilot() { pilot.locate(path, state); }
};

// A moored vessel is made fast: it stays where it is, engines stopped, rudder amidships.
inline void make_fast(vessel::VesselState& s) {
  s.speed_mps = s.rot_radps = s.rudder_rad = s.rpm_starboard = s.rpm_port = 0.0;
  s.ground_east_mps = s.ground_north_mps = 0.0;
}

}  // namespace vw::scenario

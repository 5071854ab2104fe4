#pragma once
// The departure check: a vessel whose route crosses an edge shallower than its draught, or
// passes under a bridge lower than its air draught, would ground or strike: it is refused when it
// departs. Routing (vwsim demand) keeps the margins of core/route_clearance.h on top; this check
// refuses only what cannot be sailed at all. Nets without what enc2sumo records on an edge
// (vw.least_depth_m, vw.vertical_clearance_m) refuse nothing.
#include <optional>
#include <string>
#include <vector>

#include "scenario/waterway_net.h"
#include "vessel/vessel_type.h"

namespace vw::scenario {

class DepartureCheck {
 public:
  DepartureCheck() = default;
  explicit DepartureCheck(WaterwayNet net) : net_(std::move(net)) {}

  // Why the vessel may not sail its route (the first edge it cannot sail), or nullopt.
  std::optional<std::string> refusal(const std::string& vessel_id, const vessel::VesselType& type,
                                     const std::vector<std::string>& route_edges) const;

 private:
  WaterwayNet net_;
};

}  // namespace vw::scenario

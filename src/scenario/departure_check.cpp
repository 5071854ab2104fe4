#include "scenario/departure_check.h"

#include <cstdio>

namespace vw::scenario {
namespace {
std::string metres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m", m);
  return text;
}
}  // namespace

std::optional<std::string> DepartureCheck::refusal(
    const std::string& vessel_id, const vessel::VesselType& type,
    const std::vector<std::string>& route_edges) const {
  const ClearanceNeeded needed{type.draft_m, type.air_draft_m};
  for (const std::string& id : route_edges) {
    const auto it = net_.edges.find(id);
    if (it == net_.edges.end() || WaterwayNet::may_sail(it->second, needed)) continue;
    const WaterwayEdge& e = it->second;
    std::string why;
    if (e.least_depth_m && *e.least_depth_m < needed.depth_m) {
      why = "its route crosses edge " + id + " of least charted depth " + metres(*e.least_depth_m) +
            ", less than its draught " + metres(type.draft_m);
    } else {
      why = "its route passes edge " + id + " under a clearance of " +
            metres(*e.vertical_clearance_m) + ", less than its air draught " +
            metres(type.air_draft_m);
    }
    return "vessel " + vessel_id + " (" + type.name + ") refused at departure: " + why +
           " (no route for its draught; route it with vwsim demand, docs/demand.md)";
  }
  return std::nullopt;
}

}  // namespace vw::scenario

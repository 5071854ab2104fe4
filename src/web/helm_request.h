#pragma once
// The body of POST /api/vessels/{id}/helm: the TraCI parameter protocol's keys without their
// "vw." prefix (docs/traci.md), e.g. {"control": "external", "rudder_deg": 20}. Each becomes the
// vessel parameter a TraCI client would set, checked by the same function the TraCI port checks
// with (pilot::check_helm_parameter), so that an order out of range gets the same error text.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vessel/vessel_type.h"

namespace vw::web {

struct HelmRequest {
  std::vector<std::pair<std::string, std::string>> parameters;  // (vw.* key, value), in order
  std::optional<std::string> error;                             // then nothing is to be applied
};

// `type`: the vessel's type (it is under way). "control" comes first so that a take-over and its
// first order can be given in one request.
HelmRequest parse_helm_request(const std::string& body, const vessel::VesselType& type);

}  // namespace vw::web

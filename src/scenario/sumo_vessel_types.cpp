#include "scenario/sumo_vessel_types.h"

#include <optional>
#include <utility>

#include "core/config_error.h"
#include "core/strict_number.h"

namespace vw::scenario {

const SumoVesselType& SumoVesselTypes::of(coupling::TrafficBackend& backend,
                                          const std::string& vtype_id) {
  const auto it = known_.find(vtype_id);
  if (it != known_.end()) return it->second;
  std::string name = backend.type_parameter(vtype_id, "vw.type");
  if (name.empty()) name = vtype_id;
  if (!library_->contains(name)) {
    std::string known;
    for (const auto& n : library_->names()) known += (known.empty() ? "" : ", ") + n;
    throw core::ConfigError(
        scenario_file_, "/sumo",
        "SUMO vType '" + vtype_id + "' names no vessel type of the library ('" + name + "')",
        "give the vType the id of a library type or <param key=\"vw.type\" "
        "value=\"NAME\"/>; known: " +
            known);
  }
  SumoVesselType info{library_->find(name), default_dwell_s_};
  const std::string dwell = backend.type_parameter(vtype_id, "vw.dwell_s");
  if (!dwell.empty()) {
    const std::optional<double> d = core::parse_strict_number(dwell);
    if (!d || *d < 0.0) {
      throw core::ConfigError(
          scenario_file_, "/sumo",
          "vType '" + vtype_id + "': vw.dwell_s='" + dwell + "' is not a duration",
          "give the mooring time in seconds, ≥ 0");
    }
    info.dwell_s = *d;
  }
  return known_.emplace(vtype_id, std::move(info)).first->second;
}

}  // namespace vw::scenario

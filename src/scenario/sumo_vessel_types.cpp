#include "scenario/sumo_vessel_types.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "core/config_error.h"
#include "core/strict_number.h"

namespace vw::scenario {

namespace {
// A route file's rounding of a hull (149 for 149.25) is no mismatch; a wrong type's is metres.
constexpr double kDimensionToleranceM = 1.0;
}  // namespace

std::string SumoVesselTypes::library_name(coupling::TrafficBackend& backend,
                                          const std::string& vtype_id) {
  std::string name = backend.type_parameter(vtype_id, "vw.type");
  return name.empty() ? vtype_id : name;
}

void SumoVesselTypes::read_loaded(coupling::TrafficBackend& backend) {
  for (const auto& vtype_id : backend.type_ids()) {
    if (known_.count(vtype_id)) continue;
    const std::string name = library_name(backend, vtype_id);
    if (library_->contains(name)) read(backend, vtype_id, name);
  }
}

void SumoVesselTypes::match_dimensions(coupling::TrafficBackend& backend,
                                       const std::string& vtype_id,
                                       const vessel::VesselType& type) {
  const auto sumo = backend.type_length_width_m(vtype_id);
  if (!sumo) return;
  const auto [length_m, width_m] = *sumo;
  if (std::abs(length_m - type.length_m) <= kDimensionToleranceM &&
      std::abs(width_m - type.beam_m) <= kDimensionToleranceM) {
    return;
  }
  backend.set_type_length_width_m(vtype_id, type.length_m, type.beam_m);
  std::ostringstream text;
  text << "SUMO vType '" << vtype_id << "' is " << length_m << " m long and " << width_m
       << " m wide, its vessel type '" << type.name << "' " << type.length_m << " m and "
       << type.beam_m << " m: SUMO now spaces and inserts its vessels at the vessel type's size; "
       << "give the vType length=\"" << type.length_m << "\" width=\"" << type.beam_m
       << "\" in its route file";
  warnings_.push_back(text.str());
}

const SumoVesselType& SumoVesselTypes::of(coupling::TrafficBackend& backend,
                                          const std::string& vtype_id) {
  const auto it = known_.find(vtype_id);
  if (it != known_.end()) return it->second;
  return read(backend, vtype_id, library_name(backend, vtype_id));
}

const SumoVesselType& SumoVesselTypes::read(coupling::TrafficBackend& backend,
                                            const std::string& vtype_id, const std::string& name) {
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
  match_dimensions(backend, vtype_id, *info.type);
  return known_.emplace(vtype_id, std::move(info)).first->second;
}

}  // namespace vw::scenario

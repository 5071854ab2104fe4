#pragma once
// What a SUMO vType stands for in a run: the library's vessel type (the vType id or its
// vw.type parameter) and the mooring dwell at the destination (its vw.dwell_s or the
// scenario's). Read from SUMO once per vType: each read is a round trip over TraCI.
// SUMO spaces and inserts the vessels of a vType at its length and width, so where these differ
// from the library type's, SUMO is given the library's (with a warning to mend the route file):
// else SUMO inserts a vessel into the hull of the one ahead.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coupling/traffic_backend.h"
#include "vessel/vessel_library.h"
#include "vessel/vessel_type.h"

namespace vw::scenario {

struct SumoVesselType {
  std::shared_ptr<const vessel::VesselType> type;
  double dwell_s = 0.0;
};

class SumoVesselTypes {
 public:
  // `scenario_file` names the scenario in configuration errors.
  SumoVesselTypes(const vessel::VesselLibrary& library, double default_dwell_s,
                  std::string scenario_file)
      : library_(&library),
        default_dwell_s_(default_dwell_s),
        scenario_file_(std::move(scenario_file)) {}

  // Throws core::ConfigError when the vType names no library type or has a bad vw.dwell_s.
  const SumoVesselType& of(coupling::TrafficBackend& backend, const std::string& vtype_id);
  // Reads every vType SUMO has loaded that names a library type (before the first step: SUMO
  // inserts the vessels departing at 0 with their vType's size). Others wait for their vessels.
  void read_loaded(coupling::TrafficBackend& backend);
  // The warnings of the dimensions set since the last call.
  std::vector<std::string> take_warnings() { return std::move(warnings_); }

 private:
  std::string library_name(coupling::TrafficBackend& backend, const std::string& vtype_id);
  // Reads the vType of library type `name` (its dwell, its size) and keeps it.
  const SumoVesselType& read(coupling::TrafficBackend& backend, const std::string& vtype_id,
                             const std::string& name);
  void match_dimensions(coupling::TrafficBackend& backend, const std::string& vtype_id,
                        const vessel::VesselType& type);

  const vessel::VesselLibrary* library_;
  double default_dwell_s_;
  std::string scenario_file_;
  std::map<std::string, SumoVesselType> known_;
  std::vector<std::string> warnings_;
};

}  // namespace vw::scenario

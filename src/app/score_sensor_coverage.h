#pragma once
// `vwsim score --coverage radar:ID,ais:STATION` (docs/score.md "Coverage"): the chosen sensors of
// the run's scenario turned into a score::SensorCoverage — the radars' positions, parameters
// and world (read as `vwsim run` reads them), the vessel types' heights, and the AIS stations'
// logs in the run folder.
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario.h"
#include "score/sensor_coverage.h"

namespace vw::app {

struct SensorCoverageRequest {
  std::string run_dir;
  std::vector<score::SensorChoice> sensors;
  double start_utc_s = 0;
  double ais_window_s = 30;
  double default_height_m = 5;
  std::map<std::string, std::uint32_t> mmsi_of_vessel;
};

// Throws std::runtime_error naming the scenario file and the sensor when it is not in the
// scenario, or the log file when a station's log cannot be read.
std::shared_ptr<score::SensorCoverage> build_sensor_coverage(const scenario::Scenario& s,
                                                             const SensorCoverageRequest& request,
                                                             const score::TruthTable& truth);

// The radar sites of the scenario whose (SAC, SIC) the tracks carry; unknown pairs go to
// `unmatched`.
std::vector<score::SensorChoice> radars_of_sources(const scenario::Scenario& s,
                                                   const std::set<std::pair<int, int>>& sources,
                                                   std::vector<std::pair<int, int>>& unmatched);

}  // namespace vw::app

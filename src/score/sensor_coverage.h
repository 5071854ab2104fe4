#pragma once
// The coverage of the sensors that fed the system under test, from what they could sense in the
// run (docs/score.md "Coverage"): a truth counts for a radar when it is inside the radar's
// viewshed at that step (within max_range_m, above the radar horizon and not shadowed by the
// world: radar/radar_viewshed.h, the test model-mode plots pass), and for an AIS shore station
// when the station received a message from it within the last ais_window_s (from the
// station's log of the run).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "radar/radar_parameters.h"
#include "radar/radar_scene.h"
#include "score/truth_table.h"

namespace vw::score {

struct SensorChoice {
  enum class Kind { kRadar, kAis };
  Kind kind = Kind::kRadar;
  std::string id;  // radar site id (or ship-radar vessel id), shore station name
};

// "radar:ID,ais:STATION,…"; throws std::invalid_argument naming the bad item.
std::vector<SensorChoice> parse_sensor_choices(const std::string& list);

struct CoverageRadar {
  std::string id;
  std::string vessel_id;    // ship radar: the vessel carrying it ("" = shore site)
  double x_m = 0, y_m = 0;  // shore site: the antenna, network frame
  radar::RadarParameters parameters;
};

// The messages one AIS station received: per truth vessel (index), simulation times, sorted.
struct AisReceptions {
  std::string station;
  std::map<int, std::vector<double>> times_s;
  long messages = 0, unknown_senders = 0;
};

struct SensorCoverageSetup {
  std::vector<CoverageRadar> radars;
  std::shared_ptr<const radar::StaticScene> world;  // null: open water
  std::map<std::string, double> height_of_type_m;   // top of each vessel type (air draft)
  double default_height_m = 5.0;                    // types not in the map
  std::vector<AisReceptions> ais;
  double ais_window_s = 30.0;
};

class SensorCoverage {
 public:
  SensorCoverage(SensorCoverageSetup setup, const TruthTable& truth);
  // Whether point `i` of truth step `step` is covered by one of the sensors.
  bool covers(std::size_t step, std::size_t i);
  const std::vector<std::string>& warnings() const { return warnings_; }
  // After scoring: a warning for every sensor that covered no truth at any step.
  std::vector<std::string> silent_sensors() const;

 private:
  SensorCoverageSetup s_;
  const TruthTable& truth_;
  std::vector<double> height_of_vessel_m_;
  std::vector<std::vector<int>> carrier_point_;  // per radar, per step: the carrier's point or -1
  bool radar_covers(std::size_t r, const TruthStep& st, std::size_t i);
  bool ais_covers(std::size_t a, const TruthStep& st, const TruthPoint& p) const;
  std::vector<char> radar_seen_, ais_seen_;  // covered a truth at least once
  std::vector<radar::RayHit> hits_;
  std::vector<std::string> warnings_;
};

// The log of a station (`\s:STATION,c:UNIX_S*hh\!AIVDM,…` lines, docs/ais.md): the first
// fragment of each message gives the sender's MMSI, matched to the truth's vessels by
// `mmsi_of_vessel` (id → MMSI; others: vwsim's default MMSI). Throws std::runtime_error naming the
// file when it cannot be read; a line that is not an AIVDM sentence is skipped.
AisReceptions read_ais_receptions(const std::string& log_file, const std::string& station,
                                  double start_utc_s, const TruthTable& truth,
                                  const std::map<std::string, std::uint32_t>& mmsi_of_vessel);

}  // namespace vw::score

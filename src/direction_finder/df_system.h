#pragma once
// The direction finders of a scenario as one step observer (docs/direction-finder.md): each
// shore DF takes a bearing on every VHF transmission it hears — the AIS bursts the AIS system
// reports (hear_ais_burst) and the voice calls a scenario schedules or draws — and writes one
// $PVWDB sentence per bearing to its log and UDP destination.
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "core/random_stream.h"
#include "direction_finder/df_config.h"
#include "direction_finder/shore_distance.h"
#include "io/nmea_log_writer.h"
#include "io/udp_sender.h"
#include "vessel/traffic_view.h"

namespace vw::direction_finder {

struct DfSystemContext {
  std::string scenario_file;  // for error messages
  std::string out_dir;        // relative log files go here
  std::uint64_t seed = 1;
  std::string world_file;  // the run's chart ("" = none: no multipath term)
  const core::NetGeoreference* georeference = nullptr;
};

class DfSystem : public vessel::StepObserver {
 public:
  // Throws core::ConfigError naming the JSON path when a log or UDP destination cannot be set up.
  DfSystem(DirectionFinderSetup setup, const DfSystemContext& context);
  ~DfSystem() override;

  // An AIS burst on the air at utc_s from `sender`, heard during the AIS system's on_step (before
  // this observer's); measured at the on_step whose step contains utc_s.
  void hear_ais_burst(double utc_s, core::GeoPoint sender, std::uint32_t mmsi, char channel);

  void on_step(const vessel::TrafficView& view) override;
  void finish() override;
  std::string name() const override { return "direction_finders"; }
  nlohmann::json metrics() const override;

 private:
  struct Transmission {
    double utc_s = 0.0;
    core::GeoPoint sender;
    std::uint32_t mmsi = 0;  // 0: a voice call
    char channel = 'V';
  };
  struct Station {
    DirectionFinderConfig config;
    core::RandomStream rng{0};
    std::unique_ptr<io::NmeaLogWriter> log;
    std::unique_ptr<io::UdpSender> udp;
    std::uint64_t bearings = 0, out_of_range = 0, multipath = 0;
  };
  void add_voice_calls(const vessel::TrafficView& view);
  // Measures, in time order, the pending transmissions that started before utc_s.
  void measure_before(double utc_s);

  DfSystemContext context_;
  VoiceCallConfig voice_calls_;
  std::size_t next_scheduled_ = 0;
  std::vector<Station> stations_;
  std::vector<Transmission> pending_;
  std::unique_ptr<ShoreDistance> shore_;  // when the run has a chart and a DF a multipath term
  std::vector<double> shore_m_;           // per pending transmission measured now
  std::map<std::string, core::RandomStream> voice_rng_;  // drawn calls, per vessel
  std::vector<std::string> missed_calls_;                // scheduled for a vessel not there
  std::uint64_t voice_calls_made_ = 0, ais_bursts_ = 0;
  bool finished_ = false;
};

// nullptr when the scenario has no direction finder. Throws core::ConfigError.
std::unique_ptr<DfSystem> build_df_system(const nlohmann::json& direction_finders,
                                          const nlohmann::json& voice_calls,
                                          const DfSystemContext& context);

}  // namespace vw::direction_finder

#pragma once
// The AIS system of a scenario as one step observer: a transponder on every vessel (class A or
// B), base stations and aids to navigation, all sharing one VHF data link (ais_vdl.h); each
// shore station's receiver and the own ship write what they decode (ais_output.h).
// docs/ais.md describes the model.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "ais/ais_config.h"
#include "ais/ais_output.h"
#include "ais/ais_reporting.h"
#include "ais/ais_slot_release.h"
#include "ais/ais_static_data.h"
#include "ais/ais_vdl.h"
#include "core/geodesy.h"
#include "core/random_stream.h"
#include "core/true_north_cache.h"
#include "vessel/traffic_view.h"

namespace vw::ais {

struct AisSystemSetup {
  std::string scenario_file;  // for error messages
  std::string out_dir;        // relative log files go here
  std::uint64_t seed = 1;
  const core::NetGeoreference* georeference = nullptr;  // required
};

// One burst as it goes on the air, for listeners that only need to know who sent when and
// from where (direction finders take a bearing on every burst they hear).
struct BurstOnAir {
  double utc_s = 0.0;  // start of the burst's first slot
  core::GeoPoint sender;
  std::uint32_t mmsi = 0;
  char channel = 'A';
};

// One message as a receiver decoded it (losses to collisions and range already taken), for
// listeners that show what a station receives (the web station's AIS picture).
struct MessageReceived {
  const std::string& receiver;            // the shore station's name, or "own_ship"
  double rx_utc_s = 0.0;                  // start of the burst's first slot
  const std::vector<std::uint8_t>& bits;  // the payload, one bit per element (ais_bits.h)
  const std::string& vessel_id;           // the sender's vessel; empty for base stations, aids
};

// A receiver of the system, by its name, where it is.
struct ReceiverPlace {
  std::string name;
  core::GeoPoint position;
};

class AisSystem : public vessel::StepObserver {
 public:
  using BurstListener = std::function<void(const BurstOnAir&)>;
  using ReceptionListener = std::function<void(const MessageReceived&)>;

  // Throws core::ConfigError (bad outputs, no geo-reference).
  AisSystem(AisConfig config, const AisSystemSetup& setup);
  ~AisSystem() override;

  void on_step(const vessel::TrafficView& view) override;
  void finish() override;
  std::string name() const override { return "ais"; }
  nlohmann::json metrics() const override;

  // `listener` hears every burst of every station, in slot order, during the on_step that
  // generated it (the slots of [t, t + step)); the sender's position is its true one at t.
  void add_burst_listener(BurstListener listener) {
    burst_listeners_.push_back(std::move(listener));
  }

  // `listener` hears every message any receiver decodes (not its own transmitter's), when it is
  // judged (in the step it went on the air), in slot order per receiver.
  void add_reception_listener(ReceptionListener listener) {
    reception_listeners_.push_back(std::move(listener));
  }
  std::vector<ReceiverPlace> receiver_places() const;

  // For tests: the MMSI given to a vessel (0 if it has none yet).
  std::uint32_t mmsi_of(const std::string& vessel_id) const;
  // For tests: the reporting interval a vessel's transponder uses now (0 if none).
  double interval_of(const std::string& vessel_id) const;

 private:
  enum class Kind { kShip, kBase, kAid };
  struct Station {
    Kind kind = Kind::kShip;
    TransponderClass cls = TransponderClass::kA;
    AisStaticData data;         // ships
    AidToNavigationConfig aid;  // aids
    std::string vessel_id;
    bool active = true;
    double x_m = 0.0, y_m = 0.0, antenna_height_m = 0.0, power_dbm = 41.0;
    core::GeoPoint fixed_position;  // base stations and aids
    // the latest true state (ships) at state_utc_s; course and heading from true north, the
    // velocity over ground in the net's grid frame
    double sog_kn = 0.0, cog_deg = 0.0, heading_deg = 0.0, rot_deg_per_min = 0.0;
    double ground_east_mps = 0.0, ground_north_mps = 0.0;
    core::TrueNorthCache north;
    double state_utc_s = 0.0;
    core::RandomStream rng{0};
    // schedule
    std::int64_t next_slot = -1;
    int next_channel = 0;
    double chain_interval_s = 0.0;  // the interval the reserved chain was made for
    bool itdma_pending = false;     // the next report announces a new chain (type 3)
    ReportingRateGovernor governor;
    int timeout_initial = 0;
    std::int64_t timeout_origin_frame = 0;
    double next_static_utc_s = 0.0;
    int static_channel = 0;
  };
  struct Receiver {
    std::string name;
    ReceiverSite site;
    std::unique_ptr<AisOutput> output;
    ReceptionCounters counters;
    int next_sequential_id = 0;
    bool own_ship = false;
  };

  // What a ship's report in `slot` says of its position: the fix of a whole UTC second, the
  // step's true position moved along its velocity over ground to that second.
  struct Fix {
    double utc_s = 0.0;
    core::GeoPoint position;
  };
  Fix fix_for(const Station& s, std::int64_t slot) const;
  double fix_second_of(std::int64_t slot) const;
  void admit_vessel(const vessel::VesselView& v, double utc_s);
  void update_vessel(Station& s, const vessel::VesselView& v, double t_s, double utc_s);
  void generate(std::size_t index, std::int64_t w0, std::int64_t w1,
                std::vector<AirTransmission>& out);
  void generate_ship_sotdma(std::size_t index, std::int64_t w0, std::int64_t w1,
                            std::vector<AirTransmission>& out);
  void generate_class_b_cs(std::size_t index, std::int64_t w0, std::int64_t w1,
                           std::vector<AirTransmission>& out);
  void generate_static(std::size_t index, std::int64_t w0, std::int64_t w1,
                       std::vector<AirTransmission>& out);
  void generate_fixed(std::size_t index, std::int64_t w0, std::int64_t w1,
                      std::vector<AirTransmission>& out);
  // A slot near `nominal` that the station perceives free (for a chain: also the following
  // reports of the next frame, every `chain_increment` slots on alternating channels), reserved.
  std::int64_t select_slot(std::size_t index, std::int64_t nominal, std::int64_t half_window,
                           std::int64_t earliest, int channel, int length,
                           std::int64_t chain_increment = 0);
  bool perceived_free(std::size_t index, std::int64_t slot, int channel, int length) const;
  bool chain_free(std::size_t index, std::int64_t slot, int channel, std::int64_t increment) const;
  // Reserves a SOTDMA chain: slot, slot + increment, ... on alternating channels for `frames`.
  void reserve_chain(std::size_t index, std::int64_t slot, int channel, std::int64_t increment,
                     int frames);
  double station_range_m(const Station& a, const Station& b) const;
  // Where each station is during this step's slot selection: compact, so counting the
  // stations in range of one (SOTDMA "received stations") walks 5,000 of them cache-friendly.
  struct Reach {
    double x_m = 0.0, y_m = 0.0;
    double height_root = 0.0;  // antenna_height_root(antenna_height_m)
    bool active = false;
  };
  bool within_station_range(const Reach& a, const Reach& b) const;
  std::vector<Reach> reach_;  // by station index, refreshed before generation
  int received_stations(std::size_t index) const;
  AirTransmission burst_of(const Station& s, std::int64_t slot, int channel,
                           std::vector<std::uint8_t> bits, int type) const;
  // Judges and writes the pending transmissions that end by `end_slot`, in slot order.
  void deliver(std::int64_t end_slot);
  void write_to(Receiver& r, const AirTransmission& t, bool own);
  // Real-time runs: the steady-clock instant of a UTC time, from the latest step's pacing.
  SlotReleaseQueue::Clock::time_point wall_time_of(double utc_s) const;

  AisConfig config_;
  AisSystemSetup setup_;
  std::vector<Station> stations_;
  std::unordered_map<std::string, std::size_t> station_of_vessel_;
  std::unordered_map<std::uint32_t, std::size_t> station_of_mmsi_;
  std::vector<Receiver> receivers_;
  int own_receiver_ = -1;
  std::size_t own_station_ = SIZE_MAX;
  ReservationTable reservations_;
  std::vector<AirTransmission> pending_;  // ordered by slot; the first judged_ are delivered
  std::size_t judged_ = 0;
  std::int64_t window_end_ = -1;
  double step_utc_s_ = 0.0, step_end_utc_s_ = 0.0;  // the latest step's [t, t + step) in UTC
  std::chrono::steady_clock::time_point step_wall_time_{};  // real time: when that t is due
  double wall_factor_ = 0.0;                                // 0: not a real-time run
  bool finished_ = false;
  std::vector<BurstListener> burst_listeners_;
  std::vector<ReceptionListener> reception_listeners_;

  std::uint64_t sent_by_type_[28] = {};
  std::uint64_t slot_reuse_ = 0, class_b_deferred_ = 0, mmsi_clashes_ = 0, without_ais_ = 0;
  // Real-time runs: sends the receivers' datagrams at their slots' times. Declared last, so it
  // stops before the outputs whose sockets it uses are destroyed.
  std::unique_ptr<SlotReleaseQueue> release_;
};

// Builds the AIS observer when the scenario has an "ais" or "shore_stations" section with AIS
// equipment; nullptr when there is nothing to do. Throws core::ConfigError.
std::unique_ptr<AisSystem> build_ais_system(const nlohmann::json& ais_section,
                                            const nlohmann::json& shore_stations_section,
                                            const std::string& scenario_file,
                                            const std::string& base_directory,
                                            const AisSystemSetup& setup);

}  // namespace vw::ais

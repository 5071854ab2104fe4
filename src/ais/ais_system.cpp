#include "ais/ais_system.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>

#include "ais/ais_chart_aids.h"
#include "core/angles.h"
#include "core/config_error.h"
#include "protocols/ais_bits.h"
#include "protocols/ais_messages.h"

namespace vw::ais {
namespace {

namespace pa = protocols::ais;

constexpr double kClassAPower_dbm = 41.0;          // 12.5 W
constexpr double kClassBCsPower_dbm = 33.0;        // 2 W
constexpr double kClassBSoPower_dbm = 37.0;        // 5 W
constexpr std::int64_t kRandomAccessWindow = 150;  // RATDMA: a free slot within the next 4 s
constexpr std::int64_t kCarrierSenseWindow = 37;   // class B CS: a free slot within ~1 s
constexpr int kFixedChainFrames = 8;               // FATDMA reservations are kept this far ahead

std::int64_t nominal_increment(double interval_s) {
  return std::max<std::int64_t>(1, std::llround(interval_s / kSlot_s));
}

// The sub message of a SOTDMA communication state for slot time-out `timeout`.
pa::SotdmaState sotdma_state(int timeout, std::int64_t slot, int received, std::int64_t offset) {
  pa::SotdmaState s;
  s.sync_state = pa::SyncState::kUtcDirect;
  s.slot_timeout = timeout;
  const double utc = slot_start_utc_s(slot);
  const auto day_s = static_cast<std::int64_t>(std::floor(utc)) % 86400;
  switch (timeout) {
    case 3:
    case 5:
    case 7:
      s.received_stations = std::min(received, 16383);
      break;
    case 2:
    case 4:
    case 6:
      s.slot_number = slot_number(slot);
      break;
    case 1:
      s.utc_hour = static_cast<int>(day_s / 3600);
      s.utc_minute = static_cast<int>(day_s / 60 % 60);
      break;
    default:
      s.slot_offset = static_cast<int>(std::clamp<std::int64_t>(offset, 0, 16383));
      break;
  }
  return s;
}

// The fields every position report (types 1-3, 18, 19) carries: identity, motion and the
// position of its fix, stamped with the fix's second. Station, Fix: AisSystem's.
template <class Report, class Station, class Fix>
void fill_position_fields(Report& m, const Station& s, const Fix& fix) {
  m.mmsi = s.data.mmsi;
  m.sog_kn = s.sog_kn;
  m.position = fix.position;
  m.cog_deg = s.cog_deg;
  m.heading_deg = std::fmod(std::round(s.heading_deg), 360.0);  // whole degrees, 360 sent as 0
  m.utc_second = pa::utc_second_of(fix.utc_s);
}

}  // namespace

AisSystem::AisSystem(AisConfig config, const AisSystemSetup& setup)
    : config_(std::move(config)), setup_(setup) {
  if (!setup_.georeference) {
    throw core::ConfigError(
        setup_.scenario_file, "/ais",
        "AIS needs latitude and longitude, but the SUMO network has no geo-reference",
        "use a net with a <location projParameter=...> (e.g. the demo waterway or an enc2sumo "
        "net)");
  }
  for (const auto& [id, o] : config_.by_vessel) {
    if (o.mmsi) station_of_mmsi_[*o.mmsi] = SIZE_MAX;  // reserved for that vessel
  }
  auto add_fixed = [&](Kind kind, std::uint32_t mmsi, core::GeoPoint position, double height,
                       const std::string& stream) {
    Station s;
    s.kind = kind;
    s.data.mmsi = mmsi;
    s.fixed_position = position;
    const core::NetPoint p = setup_.georeference->to_net(position);
    s.x_m = p.x_m;
    s.y_m = p.y_m;
    s.antenna_height_m = height;
    s.power_dbm = kClassAPower_dbm;
    s.rng = core::RandomStream(setup_.seed, stream);
    station_of_mmsi_[mmsi] = stations_.size();
    stations_.push_back(std::move(s));
    return stations_.size() - 1;
  };
  for (std::size_t k = 0; k < config_.stations.size(); ++k) {
    const ShoreStationConfig& st = config_.stations[k];
    const std::string path = "/shore_stations/" + st.name + "/ais/output";
    if (st.base_station_mmsi) {
      add_fixed(Kind::kBase, *st.base_station_mmsi, st.position, st.antenna_height_m,
                "ais.base." + st.name);
    }
    if (st.receiver) {
      Receiver r;
      r.name = st.name;
      const core::NetPoint p = setup_.georeference->to_net(st.position);
      r.site = {p.x_m, p.y_m, st.antenna_height_m, st.max_range_km * 1000.0, -1};
      if (st.base_station_mmsi)
        r.site.own_station = static_cast<int>(station_of_mmsi_[*st.base_station_mmsi]);
      r.output = std::make_unique<AisOutput>(st.output, st.name, setup_.out_dir,
                                             setup_.scenario_file, path);
      receivers_.push_back(std::move(r));
    }
  }
  std::vector<AidToNavigationConfig> aids = config_.aids;
  if (!config_.chart_aids.world_file.empty()) {
    for (auto& a :
         read_chart_aids(config_.chart_aids, *setup_.georeference, setup_.scenario_file)) {
      if (station_of_mmsi_.count(a.mmsi)) {
        throw core::ConfigError(setup_.scenario_file, "/ais/chart_aids/first_mmsi",
                                "chart aid MMSI " + std::to_string(a.mmsi) + " is already used",
                                "choose a first_mmsi whose block does not overlap the listed aids");
      }
      aids.push_back(a);
    }
  }
  for (const auto& a : aids) {
    const std::size_t i = add_fixed(Kind::kAid, a.mmsi, a.position, a.antenna_height_m,
                                    "ais.aid." + std::to_string(a.mmsi));
    stations_[i].aid = a;
  }
  if (config_.own_ship) {
    Receiver r;
    r.name = "own_ship";
    r.own_ship = true;
    r.site = {0, 0, 10.0, config_.vdl.ship_max_range_km * 1000.0, INT_MAX};
    r.output = std::make_unique<AisOutput>(config_.own_ship->output, "own_ship", setup_.out_dir,
                                           setup_.scenario_file, "/ais/own_ship/output");
    own_receiver_ = static_cast<int>(receivers_.size());
    receivers_.push_back(std::move(r));
  }
}

AisSystem::~AisSystem() = default;

std::uint32_t AisSystem::mmsi_of(const std::string& vessel_id) const {
  auto it = station_of_vessel_.find(vessel_id);
  return (it == station_of_vessel_.end() || it->second == SIZE_MAX)
             ? 0
             : stations_[it->second].data.mmsi;
}

double AisSystem::interval_of(const std::string& vessel_id) const {
  auto it = station_of_vessel_.find(vessel_id);
  return (it == station_of_vessel_.end() || it->second == SIZE_MAX)
             ? 0.0
             : stations_[it->second].governor.current_s();
}

void AisSystem::admit_vessel(const vessel::VesselView& v, double utc_s) {
  AisStaticData data = static_data_for(v.id, v.type, config_);
  if (data.transponder_class == TransponderClass::kNone) {
    station_of_vessel_[v.id] = SIZE_MAX;
    ++without_ais_;
    return;
  }
  const bool configured = config_.by_vessel.count(v.id) && config_.by_vessel.at(v.id).mmsi;
  if (!configured) {
    while (station_of_mmsi_.count(data.mmsi)) {
      data.mmsi = next_ship_mmsi(data.mmsi);
      ++mmsi_clashes_;
    }
  }
  Station s;
  s.kind = Kind::kShip;
  s.cls = data.transponder_class;
  s.data = data;
  s.vessel_id = v.id;
  s.antenna_height_m = data.antenna_height_m;
  s.power_dbm = s.cls == TransponderClass::kA     ? kClassAPower_dbm
                : s.cls == TransponderClass::kBCs ? kClassBCsPower_dbm
                                                  : kClassBSoPower_dbm;
  s.rng = core::RandomStream(setup_.seed, "ais." + v.id);
  // Static data first within a minute of switching on, then every 6 minutes.
  s.next_static_utc_s = utc_s + 60.0 * s.rng.uniform();
  const std::size_t index = stations_.size();
  station_of_mmsi_[data.mmsi] = index;
  station_of_vessel_[v.id] = index;
  stations_.push_back(std::move(s));
  if (config_.own_ship && config_.own_ship->vessel_id == v.id) {
    own_station_ = index;
    receivers_[own_receiver_].site.own_station = static_cast<int>(index);
    receivers_[own_receiver_].site.antenna_height_m = data.antenna_height_m;
  }
}

void AisSystem::update_vessel(Station& s, const vessel::VesselView& v, double t_s, double utc_s) {
  (void)t_s;
  const auto& st = v.state;
  s.x_m = st.x_m;
  s.y_m = st.y_m;
  s.ground_east_mps = st.ground_east_mps;
  s.ground_north_mps = st.ground_north_mps;
  s.sog_kn = core::mps_to_kn(std::hypot(st.ground_east_mps, st.ground_north_mps));
  const double gamma = s.north.true_north_grid_rad(setup_.georeference, {st.x_m, st.y_m});
  s.cog_deg =
      core::rad_to_deg(core::true_course_rad({st.ground_east_mps, st.ground_north_mps}, gamma));
  s.heading_deg = core::rad_to_deg(core::grid_to_true_rad(st.heading_rad, gamma));
  s.rot_deg_per_min = core::rad_to_deg(st.rot_radps) * 60.0;
  s.state_utc_s = utc_s;
  const double wanted = s.cls == TransponderClass::kA
                            ? class_a_interval_s(s.sog_kn, is_changing_course(s.rot_deg_per_min),
                                                 nav_status_from_motion(s.sog_kn))
                            : class_b_interval_s(s.sog_kn, s.cls == TransponderClass::kBCs);
  s.governor.update(utc_s, wanted);
}

// A transponder's GNSS gives a fix every whole UTC second; the report in a slot carries the
// latest one, which is the slot's second, except that the simulation knows no truth after the
// step that composes the report: then the step's last whole second (e.g. a class B CS report
// deferred into the next second, or static data sent by random access up to 4 s later).
double AisSystem::fix_second_of(std::int64_t slot) const {
  const double last_in_step_s = std::ceil(step_end_utc_s_ - 1e-6) - 1.0;
  return std::min(std::floor(slot_start_utc_s(slot)), last_in_step_s);
}

AisSystem::Fix AisSystem::fix_for(const Station& s, std::int64_t slot) const {
  const double utc_s = fix_second_of(slot);
  // From the step's state to the fix second: at most a second back, or forward within the step;
  // along the velocity over ground (the turn in that time is left out). Runs stepped on whole
  // seconds have their state at the fix second already and take it as it is.
  const double ahead_s = utc_s - s.state_utc_s;
  core::NetPoint p{s.x_m, s.y_m};
  if (ahead_s != 0.0) {
    p.x_m += s.ground_east_mps * ahead_s;
    p.y_m += s.ground_north_mps * ahead_s;
  }
  return {utc_s, setup_.georeference->to_geo(p)};
}

double AisSystem::station_range_m(const Station& a, const Station& b) const {
  return std::min(config_.vdl.ship_max_range_km * 1000.0,
                  radio_horizon_m(a.antenna_height_m, b.antenna_height_m));
}

bool AisSystem::within_station_range(const Reach& a, const Reach& b) const {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double r = std::min(config_.vdl.ship_max_range_km * 1000.0,
                            radio_horizon_from_roots_m(a.height_root, b.height_root));
  // Squares decide all but a hair's breadth around the range, where hypot decides as it
  // always did (the same answers, without a hypot per pair).
  const double d2 = dx * dx + dy * dy, r2 = r * r;
  if (d2 < r2 * (1.0 - 1e-9)) return true;
  if (d2 > r2 * (1.0 + 1e-9)) return false;
  return std::hypot(dx, dy) <= r;
}

bool AisSystem::perceived_free(std::size_t index, std::int64_t slot, int channel,
                               int length) const {
  for (int l = 0; l < length; ++l) {
    for (int r : reservations_.at(slot + l, channel)) {
      if (static_cast<std::size_t>(r) == index) return false;
      if (within_station_range(reach_[index], reach_[static_cast<std::size_t>(r)])) return false;
    }
  }
  return true;
}

bool AisSystem::chain_free(std::size_t index, std::int64_t slot, int channel,
                           std::int64_t increment) const {
  if (increment <= 0) return perceived_free(index, slot, channel, 1);
  // The whole span a chain may be kept (slot time-out up to 7 frames).
  const std::int64_t reports = std::max<std::int64_t>(1, 7 * kSlotsPerFrame / increment);
  for (std::int64_t k = 0; k < reports; ++k) {
    if (!perceived_free(index, slot + k * increment, (k % 2 == 0) ? channel : 1 - channel, 1))
      return false;
  }
  return true;
}

void AisSystem::reserve_chain(std::size_t index, std::int64_t slot, int channel,
                              std::int64_t increment, int frames) {
  const std::int64_t end = std::min(slot + static_cast<std::int64_t>(frames + 1) * kSlotsPerFrame,
                                    window_end_ + ReservationTable::kHorizonSlots - kSlotsPerFrame);
  int ch = channel;
  for (std::int64_t s = slot; s < end; s += increment, ch = 1 - ch) {
    reservations_.reserve(s, ch, static_cast<int>(index));
  }
}

std::int64_t AisSystem::select_slot(std::size_t index, std::int64_t nominal,
                                    std::int64_t half_window, std::int64_t earliest, int channel,
                                    int length, std::int64_t chain_increment) {
  Station& me = stations_[index];
  const std::int64_t lo = std::max(earliest, nominal - half_window);
  const std::int64_t hi =
      std::max(lo, std::min(nominal + half_window,
                            window_end_ + ReservationTable::kHorizonSlots - kSlotsPerFrame));
  std::vector<std::int64_t> free;
  for (std::int64_t c = lo; c <= hi; ++c) {
    const bool ok = chain_increment > 0 ? chain_free(index, c, channel, chain_increment)
                                        : perceived_free(index, c, channel, length);
    if (ok) free.push_back(c);
  }
  std::int64_t chosen = lo;
  if (!free.empty()) {
    chosen =
        free[std::min(free.size() - 1, static_cast<std::size_t>(me.rng.uniform() *
                                                                static_cast<double>(free.size())))];
  } else {
    // No free slot: take the one whose nearest user is farthest away (M.1371 Annex 2 §3.3.1.2).
    ++slot_reuse_;
    double best = -1.0;
    for (std::int64_t c = lo; c <= hi; ++c) {
      double nearest = 1e18;
      for (int l = 0; l < length; ++l) {
        for (int r : reservations_.at(c + l, channel)) {
          const Station& o = stations_[static_cast<std::size_t>(r)];
          nearest = std::min(nearest, static_cast<std::size_t>(r) == index
                                          ? 0.0
                                          : std::hypot(o.x_m - me.x_m, o.y_m - me.y_m));
        }
      }
      if (nearest > best) best = nearest, chosen = c;
    }
  }
  for (int l = 0; l < length; ++l)
    reservations_.reserve(chosen + l, channel, static_cast<int>(index));
  return chosen;
}

int AisSystem::received_stations(std::size_t index) const {
  const Reach& me = reach_[index];
  int n = 0;
  for (std::size_t j = 0; j < reach_.size(); ++j) {
    if (j != index && reach_[j].active && within_station_range(me, reach_[j])) ++n;
  }
  return n;
}

AirTransmission AisSystem::burst_of(const Station& s, std::int64_t slot, int channel,
                                    std::vector<std::uint8_t> bits, int type) const {
  AirTransmission t;
  t.slot = slot;
  t.length_slots = slots_for_payload_bits(bits.size());
  t.channel = channel;
  t.station = static_cast<int>(&s - stations_.data());
  t.mmsi = s.data.mmsi;
  t.message_type = type;
  t.x_m = s.x_m;
  t.y_m = s.y_m;
  t.antenna_height_m = s.antenna_height_m;
  t.power_dbm = s.power_dbm;
  t.bits = std::move(bits);
  t.fix_utc_s = s.kind == Kind::kShip ? fix_second_of(slot) : slot_start_utc_s(slot);
  return t;
}

void AisSystem::generate_ship_sotdma(std::size_t index, std::int64_t w0, std::int64_t w1,
                                     std::vector<AirTransmission>& out) {
  Station& s = stations_[index];
  const double interval = s.governor.current_s();
  const std::int64_t ni = nominal_increment(interval);
  const std::int64_t half_si = std::max<std::int64_t>(1, ni / 10);  // SI = 0.2 NI
  auto reset_timeout = [&](std::int64_t slot) {
    s.timeout_initial = 3 + static_cast<int>(s.rng.uniform() * 5.0);  // 3..7 frames
    s.timeout_origin_frame = slot / kSlotsPerFrame;
  };
  if (s.next_slot < 0) {
    // Network entry: the first report in a random free slot of the first interval (RATDMA).
    const auto first =
        w0 + static_cast<std::int64_t>(
                 s.rng.uniform() * static_cast<double>(std::min<std::int64_t>(ni, kSlotsPerFrame)));
    s.next_slot = select_slot(index, first, half_si, w0, 0, 1, ni);
    s.next_channel = 0;
    s.chain_interval_s = interval;
    reset_timeout(s.next_slot);
    reserve_chain(index, s.next_slot, 0, ni, s.timeout_initial);
    s.itdma_pending = true;
  } else if (interval != s.chain_interval_s) {
    s.itdma_pending = true;  // the next report announces the new chain (ITDMA, type 3)
    const bool faster = interval < s.chain_interval_s;
    s.chain_interval_s = interval;
    if (faster && s.next_slot > w0 + ni) {
      // Reporting faster now: do not wait for the old reservation, take a free slot soon.
      s.next_slot = select_slot(index, w0 + kRandomAccessWindow / 2, kRandomAccessWindow / 2, w0,
                                s.next_channel, 1, ni);
    }
  }
  s.next_slot = std::max(s.next_slot, w0);
  const pa::NavStatus nav = nav_status_from_motion(s.sog_kn);
  while (s.next_slot < w1) {
    const std::int64_t slot = s.next_slot;
    const int channel = s.next_channel;
    const bool itdma = s.itdma_pending;
    const int timeout = static_cast<int>(std::max<std::int64_t>(
        0, s.timeout_initial - (slot / kSlotsPerFrame - s.timeout_origin_frame)));
    std::int64_t next = 0;
    pa::SotdmaState sotdma;
    pa::ItdmaState itdma_state;
    if (itdma || timeout == 0) {
      next = select_slot(index, slot + ni, half_si, slot + 1, 1 - channel, 1, ni);
      if (itdma) {
        itdma_state.sync_state = pa::SyncState::kUtcDirect;
        itdma_state.slot_increment = static_cast<int>(std::min<std::int64_t>(next - slot, 8191));
        itdma_state.number_of_slots = 0;  // one slot
        itdma_state.keep_flag = true;
      } else {
        sotdma = sotdma_state(0, slot, 0, next - slot);
      }
      reset_timeout(next);
      reserve_chain(index, next, 1 - channel, ni, s.timeout_initial);
    } else {
      next = slot + ni;  // reserved with the chain
      sotdma = sotdma_state(timeout, slot,
                            (timeout % 2 == 1 && timeout >= 3) ? received_stations(index) : 0, 0);
    }
    int type = 0;
    std::vector<std::uint8_t> bits;
    if (s.cls == TransponderClass::kA) {
      pa::PositionReportA m;
      m.message_type = itdma ? 3 : 1;
      fill_position_fields(m, s, fix_for(s, slot));
      m.nav_status = nav;
      m.rot_deg_per_min = s.rot_deg_per_min;
      m.special_manoeuvre = 0;
      m.sotdma = sotdma;
      m.itdma = itdma_state;
      type = m.message_type;
      bits = pa::encode_position_report_a(m);
    } else {
      pa::ClassBPositionReport m;
      fill_position_fields(m, s, fix_for(s, slot));
      m.cs_unit = false;
      m.itdma_selected = itdma;
      m.sotdma = sotdma;
      m.itdma = itdma_state;
      type = 18;
      bits = pa::encode_class_b_position_report(m);
    }
    out.push_back(burst_of(s, slot, channel, std::move(bits), type));
    s.next_slot = next;
    s.next_channel = 1 - channel;
    s.chain_interval_s = interval;
    s.itdma_pending = false;
  }
}

void AisSystem::generate_class_b_cs(std::size_t index, std::int64_t w0, std::int64_t w1,
                                    std::vector<AirTransmission>& out) {
  Station& s = stations_[index];
  const std::int64_t ni = nominal_increment(s.governor.current_s());
  if (s.next_slot < 0) {
    s.next_slot =
        w0 + static_cast<std::int64_t>(
                 s.rng.uniform() * static_cast<double>(std::min<std::int64_t>(ni, kSlotsPerFrame)));
  }
  s.next_slot = std::max(s.next_slot, w0);
  while (s.next_slot < w1) {
    // Carrier sense: a few random slots of the next second; busy everywhere → try later.
    std::int64_t chosen = -1;
    for (int k = 0; k < 10 && chosen < 0; ++k) {
      const std::int64_t c =
          s.next_slot + static_cast<std::int64_t>(s.rng.uniform() * kCarrierSenseWindow);
      if (perceived_free(index, c, s.next_channel, 1)) chosen = c;
    }
    if (chosen < 0) {
      ++class_b_deferred_;
      s.next_slot += kCarrierSenseWindow;
      continue;
    }
    reservations_.reserve(chosen, s.next_channel, static_cast<int>(index));
    pa::ClassBPositionReport m;
    fill_position_fields(m, s, fix_for(s, chosen));
    m.cs_unit = true;
    out.push_back(burst_of(s, chosen, s.next_channel, pa::encode_class_b_position_report(m), 18));
    s.next_slot = chosen + ni;
    s.next_channel = 1 - s.next_channel;
  }
}

void AisSystem::generate_static(std::size_t index, std::int64_t w0, std::int64_t w1,
                                std::vector<AirTransmission>& out) {
  Station& s = stations_[index];
  if (slot_start_utc_s(w1) <= s.next_static_utc_s) return;
  const std::int64_t due = std::max(w0, first_slot_from(s.next_static_utc_s));
  s.next_static_utc_s += kStaticDataInterval_s;
  // Random access (RATDMA): a slot perceived free within 4 s from `earliest`.
  auto random_slot = [&](std::int64_t earliest, int length) {
    std::int64_t c = earliest;
    for (int k = 0; k < 20; ++k) {
      c = earliest + static_cast<std::int64_t>(s.rng.uniform() * kRandomAccessWindow);
      if (perceived_free(index, c, s.static_channel, length)) break;
      if (k == 19) ++slot_reuse_;
    }
    for (int l = 0; l < length; ++l)
      reservations_.reserve(c + l, s.static_channel, static_cast<int>(index));
    return c;
  };
  // Sends on this cycle's channel; returns the first slot after the burst. bits_for(slot): the
  // message (type 19 carries the fix of its slot; the length does not depend on the slot).
  auto emit = [&](std::int64_t earliest, const auto& bits_for, int type) {
    const int length = slots_for_payload_bits(bits_for(earliest).size());
    const std::int64_t slot = random_slot(earliest, length);
    out.push_back(burst_of(s, slot, s.static_channel, bits_for(slot), type));
    return slot + length;
  };
  const AisStaticData& d = s.data;
  if (s.cls == TransponderClass::kA) {
    pa::StaticVoyageData m;
    m.mmsi = d.mmsi;
    m.ais_version = 2;
    m.imo = d.imo;
    m.callsign = d.callsign;
    m.name = d.name;
    m.ship_type = d.ship_type;
    m.dimensions = d.dimensions;
    m.epfd = pa::Epfd::kGps;
    m.draught_m = d.draught_m;
    m.destination = d.destination;
    emit(
        due, [&](std::int64_t) { return pa::encode_static_voyage_data(m); }, 5);
  } else if (d.extended_class_b) {
    pa::ExtendedClassBPositionReport m;
    m.name = d.name;
    m.ship_type = d.ship_type;
    m.dimensions = d.dimensions;
    m.epfd = pa::Epfd::kGps;
    emit(
        due,
        [&](std::int64_t slot) {
          fill_position_fields(m, s, fix_for(s, slot));
          return pa::encode_extended_class_b_position_report(m);
        },
        19);
  } else {
    pa::StaticDataReportA a;
    a.mmsi = d.mmsi;
    a.name = d.name;
    // Part B follows part A on A's channel, well within the minute ITU-R M.1371-5 (message 24)
    // allows: receivers (gpsd among them) pair a part B with the part A before it.
    const std::int64_t after_part_a = emit(
        due, [&](std::int64_t) { return pa::encode_static_data_report_a(a); }, 24);
    pa::StaticDataReportB b;
    b.mmsi = d.mmsi;
    b.ship_type = d.ship_type;
    b.vendor_id = "VWS";
    b.callsign = d.callsign;
    b.dimensions = d.dimensions;
    b.epfd = pa::Epfd::kGps;
    emit(
        after_part_a, [&](std::int64_t) { return pa::encode_static_data_report_b(b); }, 24);
  }
  s.static_channel = 1 - s.static_channel;  // one cycle on one channel, the next on the other
}

void AisSystem::generate_fixed(std::size_t index, std::int64_t w0, std::int64_t w1,
                               std::vector<AirTransmission>& out) {
  Station& s = stations_[index];
  const bool base = s.kind == Kind::kBase;
  const std::int64_t ni =
      nominal_increment(base ? kBaseStationInterval_s : kAidToNavigationInterval_s);
  if (s.next_slot < 0) {
    // Fixed access (FATDMA): the slots an authority would assign, here spread by MMSI.
    const auto offset = static_cast<std::int64_t>(core::hash_name(std::to_string(s.data.mmsi)) %
                                                  static_cast<std::uint64_t>(ni));
    s.next_slot = w0 + ((offset - w0 % ni) % ni + ni) % ni;
    reserve_chain(index, s.next_slot, 0, ni, kFixedChainFrames);
  }
  while (s.next_slot < w1) {
    const std::int64_t slot = s.next_slot;
    const int channel = s.next_channel;
    std::vector<std::uint8_t> bits;
    int type = 0;
    if (base) {
      pa::BaseStationReport m;
      m.mmsi = s.data.mmsi;
      m.utc = pa::ais_utc_from_unix(slot_start_utc_s(slot));
      m.position_accuracy_high = true;
      m.position = s.fixed_position;
      m.epfd = pa::Epfd::kSurveyed;
      const int timeout = 7 - static_cast<int>((slot / kSlotsPerFrame) % 8);
      m.sotdma = sotdma_state(timeout, slot, received_stations(index), ni);
      bits = pa::encode_base_station_report(m);
      type = 4;
    } else {
      pa::AidToNavigationReport m;
      m.mmsi = s.data.mmsi;
      m.aid_type = s.aid.aid_type;
      m.name = s.aid.name;
      m.position_accuracy_high = true;
      m.position = s.fixed_position;
      m.epfd = pa::Epfd::kSurveyed;
      m.utc_second = pa::utc_second_of(slot_start_utc_s(slot));
      m.virtual_aid = s.aid.virtual_aid;
      bits = pa::encode_aid_to_navigation_report(m);
      type = 21;
    }
    const int length = slots_for_payload_bits(bits.size());
    out.push_back(burst_of(s, slot, channel, std::move(bits), type));
    s.next_slot = slot + ni;
    s.next_channel = 1 - channel;
    // Keep the fixed reservations kFixedChainFrames ahead.
    const std::int64_t ahead = (kFixedChainFrames * kSlotsPerFrame / ni + 1) * ni;
    const int ahead_channel = ((ahead / ni) % 2 == 0) ? channel : 1 - channel;
    for (int l = 0; l < length; ++l)
      reservations_.reserve(slot + ahead + l, ahead_channel, static_cast<int>(index));
  }
}

void AisSystem::generate(std::size_t index, std::int64_t w0, std::int64_t w1,
                         std::vector<AirTransmission>& out) {
  Station& s = stations_[index];
  if (s.kind != Kind::kShip) {
    generate_fixed(index, w0, w1, out);
    return;
  }
  if (s.cls == TransponderClass::kBCs) {
    generate_class_b_cs(index, w0, w1, out);
  } else {
    generate_ship_sotdma(index, w0, w1, out);
  }
  generate_static(index, w0, w1, out);
}

void AisSystem::on_step(const vessel::TrafficView& view) {
  if (finished_) return;
  const std::int64_t w0 = first_slot_from(view.utc_s);
  const std::int64_t w1 = std::max(w0 + 1, first_slot_from(view.utc_s + view.step_s));
  window_end_ = w1;
  step_utc_s_ = view.utc_s;
  step_end_utc_s_ = view.utc_s + view.step_s;
  step_wall_time_ = view.wall_time;
  wall_factor_ = view.wall_factor;
  if (wall_factor_ > 0.0 && !release_) release_ = std::make_unique<SlotReleaseQueue>();
  std::vector<char> seen(stations_.size(), 0);
  for (const auto& v : view.vessels) {
    auto it = station_of_vessel_.find(v.id);
    if (it == station_of_vessel_.end()) {
      admit_vessel(v, view.utc_s);
      it = station_of_vessel_.find(v.id);
      seen.resize(stations_.size(), 0);
    }
    if (it->second == SIZE_MAX) continue;
    seen[it->second] = 1;
    update_vessel(stations_[it->second], v, view.t_s, view.utc_s);
  }
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    Station& s = stations_[i];
    if (s.kind == Kind::kShip && s.active && !seen[i]) {
      s.active = false;  // the vessel left the simulation
      station_of_vessel_.erase(s.vessel_id);
    }
  }
  if (own_receiver_ >= 0 && own_station_ != SIZE_MAX && stations_[own_station_].active) {
    receivers_[own_receiver_].site.x_m = stations_[own_station_].x_m;
    receivers_[own_receiver_].site.y_m = stations_[own_station_].y_m;
  }
  reach_.resize(stations_.size());
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const Station& s = stations_[i];
    reach_[i] = {s.x_m, s.y_m, antenna_height_root(s.antenna_height_m), s.active};
  }
  std::vector<AirTransmission> fresh;
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    if (stations_[i].active) generate(i, w0, w1, fresh);
  }
  std::sort(fresh.begin(), fresh.end(), [](const AirTransmission& a, const AirTransmission& b) {
    if (a.slot != b.slot) return a.slot < b.slot;
    if (a.channel != b.channel) return a.channel < b.channel;
    if (a.mmsi != b.mmsi) return a.mmsi < b.mmsi;
    return a.message_type < b.message_type;
  });
  for (auto& t : fresh) {
    if (t.message_type < 28) ++sent_by_type_[t.message_type];
  }
  for (const auto& listener : burst_listeners_) {
    for (const auto& t : fresh) {
      const Station& s = stations_[static_cast<std::size_t>(t.station)];
      const core::GeoPoint sender =
          s.kind == Kind::kShip ? setup_.georeference->to_geo({s.x_m, s.y_m}) : s.fixed_position;
      listener({slot_start_utc_s(t.slot), sender, t.mmsi, channel_letter(t.channel)});
    }
  }
  // fresh starts at w0 or later; everything pending is earlier, so the order holds.
  pending_.insert(pending_.end(), std::make_move_iterator(fresh.begin()),
                  std::make_move_iterator(fresh.end()));
  std::stable_sort(
      pending_.begin() + static_cast<std::ptrdiff_t>(judged_), pending_.end(),
      [](const AirTransmission& a, const AirTransmission& b) { return a.slot < b.slot; });
  // Judge this window now: later steps only add slots from w1 on, so everything that overlaps a
  // transmission ending by w1 is known. One that runs past w1 waits for the next step.
  deliver(w1);
  reservations_.advance_to(w0);
}

void AisSystem::write_to(Receiver& r, const AirTransmission& t, bool own) {
  pa::VdmOptions options;
  options.own_ship = own;
  options.channel = channel_letter(t.channel);
  const auto sentences = pa::vdm_sentences(t.bits, options, r.next_sequential_id);
  if (sentences.size() > 1) r.next_sequential_id = (r.next_sequential_id + 1) % 10;
  if (!release_) {
    r.output->write(sentences, slot_start_utc_s(t.slot));
    return;
  }
  // Real time: it leaves when the receiver has heard the whole burst (the end of its slots).
  const TimedRelease release{release_.get(),
                             wall_time_of(slot_start_utc_s(t.slot + t.length_slots))};
  r.output->write(sentences, slot_start_utc_s(t.slot), &release);
}

SlotReleaseQueue::Clock::time_point AisSystem::wall_time_of(double utc_s) const {
  const std::chrono::duration<double> after_step((utc_s - step_utc_s_) / wall_factor_);
  return step_wall_time_ +
         std::chrono::duration_cast<SlotReleaseQueue::Clock::duration>(after_step);
}

void AisSystem::deliver(std::int64_t end_slot) {
  std::size_t end = judged_;
  while (end < pending_.size() && pending_[end].slot + pending_[end].length_slots <= end_slot)
    ++end;
  if (end > judged_) {
    for (auto& r : receivers_) {
      const bool own_active =
          r.own_ship && own_station_ != SIZE_MAX && stations_[own_station_].active;
      if (r.own_ship && !own_active) continue;
      const auto got =
          receive(pending_, judged_, end, r.site, config_.vdl.capture_ratio_db, r.counters);
      std::size_t g = 0;
      for (std::size_t k = judged_; k < end; ++k) {
        const AirTransmission& t = pending_[k];
        if (t.station == r.site.own_station) {
          write_to(r, t, true);  // the own transponder's (or base station's) reports: VDO
        } else if (g < got.size() && got[g] == k) {
          write_to(r, t, false);
          for (const auto& listener : reception_listeners_) {
            const Station& sender = stations_[static_cast<std::size_t>(t.station)];
            listener({r.name, slot_start_utc_s(t.slot), t.bits, sender.vessel_id});
          }
          ++g;
        }
      }
    }
  }
  judged_ = end;
  // Keep what may still overlap a transmission not judged yet (none is longer than 3 slots).
  const std::int64_t open_from =
      judged_ < pending_.size() ? std::min(end_slot, pending_[judged_].slot) : end_slot;
  std::size_t drop = 0;
  while (drop < judged_ && pending_[drop].slot + 3 < open_from) ++drop;
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(drop));
  judged_ -= drop;
}

std::vector<ReceiverPlace> AisSystem::receiver_places() const {
  std::vector<ReceiverPlace> places;
  for (const auto& r : receivers_) {
    places.push_back({r.name, setup_.georeference->to_geo({r.site.x_m, r.site.y_m})});
  }
  return places;
}

void AisSystem::finish() {
  if (finished_) return;
  deliver(INT64_MAX);
  // Real time: the last step's slots still go out at their times, before the sockets close
  // (what random access put after the end of the run is in the logs only).
  if (release_) release_->drain(wall_time_of(step_end_utc_s_));
  for (auto& r : receivers_) r.output->finish();
  finished_ = true;
  // Checked at load time when the demand is known (scenario.cpp); with TraCI clients or extra
  // SUMO demand it is only known now. An own ship that never came wrote no own-ship output.
  if (config_.own_ship && own_station_ == SIZE_MAX) {
    std::fprintf(stderr,
                 "vwsim: warning: %s: /ais/own_ship/vessel: vessel '%s' never appeared in the run, "
                 "so no own-ship "
                 "AIS output was written (name a vessel id SUMO creates)\n",
                 setup_.scenario_file.empty() ? "<embedded>" : setup_.scenario_file.c_str(),
                 config_.own_ship->vessel_id.c_str());
  }
}

nlohmann::json AisSystem::metrics() const {
  nlohmann::json sent = nlohmann::json::object();
  std::uint64_t total = 0;
  for (int t = 0; t < 28; ++t) {
    if (sent_by_type_[t]) sent[std::to_string(t)] = sent_by_type_[t], total += sent_by_type_[t];
  }
  std::uint64_t a = 0, b = 0, base = 0, aid = 0;
  for (const auto& s : stations_) {
    if (s.kind == Kind::kBase)
      ++base;
    else if (s.kind == Kind::kAid)
      ++aid;
    else if (s.cls == TransponderClass::kA)
      ++a;
    else
      ++b;
  }
  nlohmann::json receivers = nlohmann::json::object();
  for (const auto& r : receivers_) {
    nlohmann::json j = r.output->metrics();
    j["received"] = r.counters.received;
    j["lost_collision"] = r.counters.lost_collision;
    j["received_by_capture"] = r.counters.captured;
    j["out_of_range"] = r.counters.out_of_range;
    receivers[r.name] = j;
  }
  return {{"transmitted", total},
          {"transmitted_by_type", sent},
          {"transponders",
           {{"class_a", a}, {"class_b", b}, {"base_stations", base}, {"aids_to_navigation", aid}}},
          {"vessels_without_ais", without_ais_},
          {"mmsi_clashes_resolved", mmsi_clashes_},
          {"slot_reuse", slot_reuse_},
          {"class_b_deferred", class_b_deferred_},
          {"receivers", receivers}};
}

std::unique_ptr<AisSystem> build_ais_system(const nlohmann::json& ais_section,
                                            const nlohmann::json& shore_stations_section,
                                            const std::string& scenario_file,
                                            const std::string& base_directory,
                                            const AisSystemSetup& setup) {
  AisConfig config =
      parse_ais_config(ais_section, shore_stations_section, scenario_file, base_directory);
  if (ais_section.is_null() && config.stations.empty())
    return nullptr;  // shore stations without AIS
  return std::make_unique<AisSystem>(std::move(config), setup);
}

}  // namespace vw::ais

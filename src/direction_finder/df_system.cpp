#include "direction_finder/df_system.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "core/config_error.h"
#include "direction_finder/df_sentence.h"

namespace vw::direction_finder {

DfSystem::DfSystem(DirectionFinderSetup setup, const DfSystemContext& context)
    : context_(context), voice_calls_(std::move(setup.voice_calls)) {
  for (std::size_t i = 0; i < setup.stations.size(); ++i) {
    const std::string path = "/direction_finders/" + std::to_string(i);
    Station s;
    s.config = std::move(setup.stations[i]);
    s.rng = core::RandomStream(context_.seed, "df." + s.config.id);
    if (s.config.udp) {
      io::UdpSenderOptions o;
      o.host = s.config.udp->host;
      o.port = s.config.udp->port;
      o.bind_address = s.config.udp->bind_address;
      try {
        s.udp = std::make_unique<io::UdpSender>(o);
      } catch (const io::UdpSenderError& e) {
        throw core::ConfigError(
            context_.scenario_file, path + "/udp", e.what(),
            "give a reachable host and port; bind_address must be an address of this host");
      }
    }
    stations_.push_back(std::move(s));
  }
  double search_m = 0.0;
  for (const Station& s : stations_) search_m = std::max(search_m, s.config.model.multipath_land_m);
  if (!context_.world_file.empty() && context_.georeference && search_m > 0.0) {
    try {
      shore_ = std::make_unique<ShoreDistance>(context_.world_file, search_m);
    } catch (const std::runtime_error& e) {
      throw core::ConfigError(context_.scenario_file, "/world", e.what(),
                              "give enc2sumo's NAME.world.json, or set multipath_land_m to 0");
    }
  }
  // Logs last: every UDP destination is known good before a file exists.
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    Station& s = stations_[i];
    if (s.config.log_file.empty()) continue;
    const std::filesystem::path p = std::filesystem::path(context_.out_dir) / s.config.log_file;
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    try {
      s.log = std::make_unique<io::NmeaLogWriter>(p.string(), s.config.log_timestamps);
    } catch (const std::runtime_error& e) {
      throw core::ConfigError(context_.scenario_file,
                              "/direction_finders/" + std::to_string(i) + "/log_file", e.what(),
                              "the output folder must be writable");
    }
  }
}

DfSystem::~DfSystem() = default;

void DfSystem::hear_ais_burst(double utc_s, core::GeoPoint sender, std::uint32_t mmsi,
                              char channel) {
  if (finished_) return;
  ++ais_bursts_;
  pending_.push_back({utc_s, sender, mmsi, channel});
}

void DfSystem::add_voice_calls(const vessel::TrafficView& view) {
  const double step_end_s = view.t_s + view.step_s;
  auto call_from = [&](const vessel::VesselView& v, double t_s) {
    if (!view.georeference) return;
    // Where the vessel is at the call, carried on from this step at its ground velocity.
    const double dt_s = t_s - view.t_s;
    const core::GeoPoint at =
        view.georeference->to_geo({v.state.x_m + v.state.ground_east_mps * dt_s,
                                   v.state.y_m + v.state.ground_north_mps * dt_s});
    pending_.push_back({view.utc_s + dt_s, at, 0, 'V'});
    ++voice_calls_made_;
  };
  while (next_scheduled_ < voice_calls_.scheduled.size() &&
         voice_calls_.scheduled[next_scheduled_].t_s < step_end_s) {
    const ScheduledVoiceCall& c = voice_calls_.scheduled[next_scheduled_++];
    const auto it = std::find_if(view.vessels.begin(), view.vessels.end(),
                                 [&](const vessel::VesselView& v) { return v.id == c.vessel; });
    if (it == view.vessels.end() || !view.georeference)
      missed_calls_.push_back(c.vessel);
    else
      call_from(*it, c.t_s);
  }
  if (voice_calls_.rate_per_vessel_h <= 0.0) return;
  // A Poisson process per vessel: at most one call per step, with probability rate · step.
  const double p = std::min(1.0, voice_calls_.rate_per_vessel_h * view.step_s / 3600.0);
  for (const auto& v : view.vessels) {
    auto it = voice_rng_.find(v.id);
    if (it == voice_rng_.end())
      it = voice_rng_.emplace(v.id, core::RandomStream(context_.seed, "df.voice." + v.id)).first;
    if (it->second.uniform() < p) call_from(v, view.t_s + view.step_s * it->second.uniform());
  }
}

void DfSystem::measure_before(double utc_s) {
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Transmission& a, const Transmission& b) { return a.utc_s < b.utc_s; });
  const auto end =
      std::lower_bound(pending_.begin(), pending_.end(), utc_s,
                       [](const Transmission& t, double limit) { return t.utc_s < limit; });
  // The transmitter's distance to the nearest shore (negative: none within any station's
  // multipath distance, or no chart), once per transmission for every station.
  shore_m_.clear();
  for (auto it = pending_.begin(); it != end; ++it)
    shore_m_.push_back(shore_ ? shore_->distance_m(context_.georeference->to_net(it->sender))
                              : -1.0);
  for (Station& s : stations_) {
    for (auto it = pending_.begin(); it != end; ++it) {
      const Transmission& t = *it;
      const double shore_m = shore_m_[static_cast<std::size_t>(it - pending_.begin())];
      const auto b = measure_bearing(s.config.position, t.sender, shore_m, s.config.model, s.rng);
      if (!b) {
        ++s.out_of_range;
        continue;
      }
      ++s.bearings;
      s.multipath += shore_m >= 0.0 && shore_m < s.config.model.multipath_land_m;
      DfReport r;
      r.station = s.config.id;
      r.utc_s = t.utc_s;
      r.bearing_deg = b->measured_bearing_deg;
      r.sigma_deg = b->sigma_deg;
      if (t.mmsi != 0 && s.config.report_mmsi) r.mmsi = t.mmsi;
      r.channel = t.channel;
      const std::string sentence = df_sentence(r);
      if (s.log) s.log->write(t.utc_s, sentence);
      if (s.udp)
        s.udp->send({reinterpret_cast<const std::uint8_t*>(sentence.data()), sentence.size()});
    }
  }
  pending_.erase(pending_.begin(), end);
}

void DfSystem::on_step(const vessel::TrafficView& view) {
  if (finished_) return;
  add_voice_calls(view);
  // Later steps add only transmissions from their own start on (AIS slots at or after it), so
  // everything before the end of this step is complete; a random-access AIS burst may be due
  // seconds ahead and waits.
  measure_before(view.utc_s + view.step_s);
}

void DfSystem::finish() {
  if (finished_) return;
  measure_before(std::numeric_limits<double>::infinity());
  finished_ = true;
  for (Station& s : stations_) {
    if (s.log) s.log->finish();
  }
  for (std::size_t k = next_scheduled_; k < voice_calls_.scheduled.size(); ++k)
    missed_calls_.push_back(voice_calls_.scheduled[k].vessel);  // after the run's end
  next_scheduled_ = voice_calls_.scheduled.size();
  if (!missed_calls_.empty()) {
    std::fprintf(stderr,
                 "vwsim: warning: %s: /voice_calls: %zu scheduled call(s) found no vessel (first: "
                 "'%s'), so no bearing was taken (name a vessel id SUMO creates, at a time it is "
                 "under way)\n",
                 context_.scenario_file.empty() ? "<embedded>" : context_.scenario_file.c_str(),
                 missed_calls_.size(), missed_calls_.front().c_str());
  }
}

nlohmann::json DfSystem::metrics() const {
  nlohmann::json stations = nlohmann::json::object();
  for (const Station& s : stations_) {
    nlohmann::json j{{"bearings", s.bearings},
                     {"out_of_range", s.out_of_range},
                     {"multipath_bearings", s.multipath}};
    if (s.log) j["log_file"] = s.log->path();
    if (s.udp) {
      const auto c = s.udp->counters();
      j["udp"] = {{"destination", s.udp->destination_name()},
                  {"sent_datagrams", c.sent_datagrams},
                  {"dropped", c.dropped()}};
    }
    stations[s.config.id] = j;
  }
  return {{"ais_bursts_heard", ais_bursts_},
          {"voice_calls", voice_calls_made_},
          {"voice_calls_missed", missed_calls_.size()},
          {"multipath", shore_ ? "on" : "off (no world file or no geo-reference)"},
          {"stations", stations}};
}

std::unique_ptr<DfSystem> build_df_system(const nlohmann::json& direction_finders,
                                          const nlohmann::json& voice_calls,
                                          const DfSystemContext& context) {
  DirectionFinderSetup setup =
      parse_direction_finders(direction_finders, voice_calls, context.scenario_file);
  if (setup.stations.empty()) return nullptr;
  return std::make_unique<DfSystem>(std::move(setup), context);
}

}  // namespace vw::direction_finder

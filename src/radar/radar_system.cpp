#include "radar/radar_system.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "core/angles.h"
#include "core/config_error.h"
#include "core/random_stream.h"
#include "core/true_north_cache.h"
#include "io/pcap_writer.h"
#include "io/udp_sender.h"
#include "protocols/asterix_cat240.h"
#include "radar/ppi_image.h"
#include "radar/radar_physics.h"
#include "radar/radar_processor.h"
#include "radar/radar_video.h"

namespace vw::radar {

namespace cat = protocols::cat240;

VesselBox vessel_box(const vessel::VesselType& type, const vessel::VesselState& state) {
  VesselBox b;
  b.x_m = state.x_m;
  b.y_m = state.y_m;
  b.heading_rad = state.heading_rad;
  b.length_m = std::max(type.length_m, 2.0);
  b.beam_m = std::max(type.beam_m, 1.0);
  b.superstructure_height_m = std::max(type.air_draft_m, 1.0);
  b.hull_height_m = std::clamp(0.1 * b.length_m, 0.8, b.superstructure_height_m);
  b.superstructure_length_m = std::max(3.0, 0.25 * b.length_m);
  b.rcs_m2 = ship_rcs_m2(b.length_m, b.beam_m, type.draft_m, 9.41e9);
  return b;
}

struct RadarSystem::Unit {
  RadarSiteConfig config;
  bool on_vessel = false;
  std::string vessel_id;
  RadarVideo video;
  std::optional<io::UdpSender> udp;
  std::optional<io::PcapWriter> pcap;
  io::Ipv4Endpoint source, destination;
  bool started = false, active = true;
  double start_t_s = 0;
  std::uint64_t emitted = 0;  // spokes since start
  std::uint32_t sequence = 0;
  std::vector<std::uint8_t> spokes, revolution_video;
  std::uint64_t datagrams = 0, bytes = 0, saturated = 0, pictures = 0;
  std::uint64_t spokes_lost = 0;  // swept while the radar was out of order (radar_failure)
  core::TrueNorthCache north;     // γ along a vessel radar's track
  std::unique_ptr<RadarProcessor> processor;  // plots and tracks, when configured

  Unit(const RadarSiteConfig& c, std::shared_ptr<const StaticScene> world,
       std::shared_ptr<const VesselScene> vessels, const RadarEffects& fx, std::uint64_t seed)
      : config(c),
        video(c.parameters, std::move(world), std::move(vessels), fx,
              seed ^ core::hash_name("radar." + c.id)) {}
};

RadarSystem::RadarSystem(RadarSectionConfig config, const RadarSystemSetup& setup)
    : RadarSystem(
          config, setup,
          std::make_shared<const StaticScene>(
              config.world_file.empty() ? RadarWorld{}
                                        : load_radar_world(config.world_file, config.world))) {}

RadarSystem::RadarSystem(RadarSectionConfig config, const RadarSystemSetup& setup,
                         std::shared_ptr<const StaticScene> world)
    : config_(std::move(config)),
      setup_(setup),
      world_(std::move(world)),
      vessels_(std::make_shared<VesselScene>()) {
  if (!config_.sea_state_given) {
    config_.effects.sea_state =
        sea_state_from_wind(std::hypot(setup_.wind.east_mps, setup_.wind.north_mps));
  }
  if (std::hypot(setup_.wind.east_mps, setup_.wind.north_mps) > 0) {
    config_.effects.upwind_deg =
        core::rad_to_deg(core::heading_of_rad(-setup_.wind.east_mps, -setup_.wind.north_mps));
  }
  for (const auto& s : config_.sites) add_unit(s, false, "");
}

RadarSystem::~RadarSystem() = default;

void RadarSystem::add_unit(const RadarSiteConfig& c, bool on_vessel, const std::string& vessel_id) {
  auto u = std::make_unique<Unit>(c, world_, vessels_, config_.effects, setup_.seed);
  u->on_vessel = on_vessel;
  u->vessel_id = vessel_id;
  if (on_vessel) u->config.id = c.id + "." + vessel_id;
  if (!on_vessel) {
    u->video.set_antenna(c.x_m, c.y_m, -1,
                         core::true_north_grid_rad(setup_.georeference, {c.x_m, c.y_m}));
    if (u->video.antenna_over_land() &&
        c.parameters.antenna_height_m <= world_->world().land_height_m) {
      throw core::ConfigError(config_.file, c.json_path + "/parameters/antenna_height_m",
                              "the site is on land and its antenna (" +
                                  std::to_string(c.parameters.antenna_height_m) +
                                  " m) is not above the terrain (" +
                                  std::to_string(world_->world().land_height_m) + " m)",
                              "raise the antenna above land_height_m or move the site");
    }
  }
  const auto index = static_cast<std::uint16_t>(units_.size());
  u->source = {0x7F000001, c.output.source_port != 0 ? c.output.source_port
                                                     : static_cast<std::uint16_t>(40000 + index)};
  if (c.output.udp) {
    io::UdpSenderOptions o;
    o.host = c.output.udp_host;
    o.port = c.output.udp_port;
    try {
      u->udp.emplace(o);
    } catch (const io::UdpSenderError& e) {
      throw core::ConfigError(config_.file, c.json_path + "/udp", e.what(),
                              "a reachable host and port");
    }
    u->destination = {u->udp->destination_address(), c.output.udp_port};
  } else {
    u->destination = {0x7F000001, c.output.udp_port};
  }
  if (!c.output.pcap_file.empty()) {
    std::string name = c.output.pcap_file;
    if (on_vessel) name = std::filesystem::path(name).stem().string() + "." + vessel_id + ".pcap";
    const std::filesystem::path p = std::filesystem::path(setup_.out_dir) / name;
    try {
      u->pcap.emplace(p.string());
    } catch (const std::exception& e) {
      throw core::ConfigError(config_.file, c.json_path + "/pcap", e.what());
    }
  }
  if (c.processing.mode != ProcessingMode::kNone) {
    RadarProcessorSetup ps;
    ps.scenario_file = config_.file;
    ps.json_path = c.json_path;
    ps.radar_id = u->config.id;
    ps.out_dir = setup_.out_dir;
    if (on_vessel) ps.file_suffix = "." + vessel_id;
    ps.georeference = setup_.georeference;
    ps.seed = setup_.seed;
    ps.index = index;
    ps.sac = c.output.sac;
    ps.sic = c.output.sic;
    ps.ship_radar = on_vessel;
    ps.sea_state = u->video.effects().sea_state;
    ps.rain = u->video.effects().rain;
    u->processor = std::make_unique<RadarProcessor>(c.processing, c.parameters, world_, ps);
  }
  // A shore site's static echoes before the run starts, not in its first (paced) step.
  if (!on_vessel && c.processing.mode != ProcessingMode::kModel) u->video.prepare_static_cache();
  units_.push_back(std::move(u));
}

// Weather events (docs/scenario.md) reach every radar at their time: a new sea state, new rain
// cells, or — for radars whose sea state follows the wind (no sea_state configured) — a new
// wind, sampled at the antenna. Radars that appear later start from the same weather.
void RadarSystem::follow_weather(const vessel::TrafficView& view) {
  if (!view.environment || !view.environment->sea_and_rain) return;
  const auto& schedule = *view.environment->sea_and_rain;
  const std::size_t changes = schedule.changes_at(view.t_s);
  if (changes == weather_changes_) return;
  weather_changes_ = changes;
  const world::SeaAndRain now = schedule.at(view.t_s);
  if (now.rain_cells) {
    config_.effects.rain.clear();
    for (const auto& c : *now.rain_cells)
      config_.effects.rain.push_back({c.x_m, c.y_m, c.radius_m, c.rate_mm_h});
  }
  if (now.sea_state) {
    config_.effects.sea_state = *now.sea_state;
    config_.sea_state_given = true;
  }
  for (auto& u : units_) {
    double sea_state = config_.effects.sea_state, upwind_deg = u->video.effects().upwind_deg;
    if (now.wind) {
      const world::FlowVector w =
          now.wind->at(u->video.antenna_x_m(), u->video.antenna_y_m(), view.t_s);
      if (!config_.sea_state_given)
        sea_state = sea_state_from_wind(std::hypot(w.east_mps, w.north_mps));
      if (std::hypot(w.east_mps, w.north_mps) > 0)
        upwind_deg = core::rad_to_deg(core::heading_of_rad(-w.east_mps, -w.north_mps));
    }
    u->video.set_weather(sea_state, upwind_deg, config_.effects.rain);
    if (u->processor) u->processor->set_weather(sea_state, config_.effects.rain);
  }
  if (now.wind && !units_.empty()) {
    config_.effects.sea_state = units_.front()->video.effects().sea_state;
    config_.effects.upwind_deg = units_.front()->video.effects().upwind_deg;
  }
}

void RadarSystem::on_step(const vessel::TrafficView& view) {
  std::vector<VesselBox> boxes;
  boxes.reserve(view.vessels.size());
  for (const auto& v : view.vessels) boxes.push_back(vessel_box(v.type, v.state));
  vessels_->update(boxes);

  // Radars on vessels appear with their vessels.
  for (const RadarSiteConfig& c : config_.vessel_radars) {
    for (const auto& v : view.vessels) {
      const bool match = c.vessel_id.empty() ? v.type.name == c.vessel_type : v.id == c.vessel_id;
      if (!match) continue;
      const bool exists = std::any_of(units_.begin(), units_.end(), [&](const auto& u) {
        return u->on_vessel && u->vessel_id == v.id && u->config.json_path == c.json_path;
      });
      if (!exists) add_unit(c, true, v.id);
    }
  }

  follow_weather(view);

  std::vector<PpiMarker> markers;
  for (const auto& b : boxes) markers.push_back({b.x_m, b.y_m});
  std::vector<ModelTarget> targets;  // for radars in model mode
  for (auto& u : units_) {
    if (!u->active) continue;
    if (u->on_vessel) {
      const auto it = std::find_if(view.vessels.begin(), view.vessels.end(),
                                   [&](const auto& v) { return v.id == u->vessel_id; });
      if (it == view.vessels.end()) {  // the ship arrived: its radar stops
        u->active = false;
        continue;
      }
      u->video.set_antenna(
          it->state.x_m, it->state.y_m, static_cast<int>(it - view.vessels.begin()),
          u->north.true_north_grid_rad(setup_.georeference, {it->state.x_m, it->state.y_m}));
    }
    if (u->processor) {
      double own_east = 0, own_north = 0;
      int own = -1;
      if (u->on_vessel) {
        const auto it = std::find_if(view.vessels.begin(), view.vessels.end(),
                                     [&](const auto& v) { return v.id == u->vessel_id; });
        own = static_cast<int>(it - view.vessels.begin());
        own_east = it->state.ground_east_mps;
        own_north = it->state.ground_north_mps;
      }
      const double x = u->video.antenna_x_m(), y = u->video.antenna_y_m();
      u->processor->set_antenna(x, y, u->north.true_north_grid_rad(setup_.georeference, {x, y}),
                                own, own_east, own_north);
    }
    const RadarParameters& p = u->video.parameters();
    const auto azimuth_count = static_cast<std::uint64_t>(p.azimuths);
    const auto cell_count = static_cast<std::size_t>(p.range_cells);
    if (!u->started) {
      u->started = true;
      u->start_t_s = view.t_s;
      if (u->processor) u->processor->start(view.t_s);
    }
    const auto due = static_cast<std::uint64_t>(std::floor(
        (view.t_s - u->start_t_s) / p.rotation_period_s * static_cast<double>(azimuth_count)));
    if (out_of_order(*u, view.t_s)) {  // a failed radar sends nothing; its sweep is lost
      u->spokes_lost += due - std::min(due, u->emitted);
      u->emitted = std::max(u->emitted, due);
      continue;
    }
    // Model mode renders no video: the processor draws plots for the swept sector instead.
    if (u->processor && u->processor->mode() == ProcessingMode::kModel) {
      if (targets.empty() && !boxes.empty()) {
        for (std::size_t k = 0; k < boxes.size(); ++k) {
          const auto& st = view.vessels[k].state;
          targets.push_back({boxes[k].x_m, boxes[k].y_m, st.ground_east_mps, st.ground_north_mps,
                             boxes[k].superstructure_height_m, boxes[k].rcs_m2});
        }
      }
      u->processor->sweep(u->emitted, due - u->emitted, targets, view.t_s);
      u->emitted = std::max(u->emitted, due);
      u->processor->end_step(view.t_s, view.utc_s);
      if (listener_) {
        listener_->processed(u->config.id, p, view.t_s, u->video.antenna_x_m(),
                             u->video.antenna_y_m(), u->video.true_north_grid_rad(),
                             u->processor->step_plots(), u->processor->tracks());
      }
      continue;
    }
    while (u->emitted < due) {
      const std::uint64_t rev = u->emitted / azimuth_count;
      const auto s0 = static_cast<std::uint32_t>(u->emitted % azimuth_count);
      const auto n =
          static_cast<std::uint32_t>(std::min<std::uint64_t>(due - u->emitted, azimuth_count - s0));
      u->spokes.resize(static_cast<std::size_t>(n) * cell_count);
      u->video.render(s0, n, rev, u->spokes.data());
      if (u->processor) u->processor->add_spokes(u->emitted, n, u->spokes.data());
      if (listener_) {
        listener_->spokes(u->config.id, p, view.t_s, u->video.antenna_x_m(), u->video.antenna_y_m(),
                          u->emitted, n, u->spokes.data());
      }
      const bool picture = std::find(u->config.output.ppi_revolutions.begin(),
                                     u->config.output.ppi_revolutions.end(),
                                     rev) != u->config.output.ppi_revolutions.end();
      if (picture) {
        u->revolution_video.resize(static_cast<std::size_t>(azimuth_count) * cell_count);
        std::copy(u->spokes.begin(), u->spokes.end(),
                  u->revolution_video.begin() + static_cast<std::ptrdiff_t>(s0 * cell_count));
      }
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t s = s0 + i;
        const double t = u->start_t_s + (static_cast<double>(rev) +
                                         (s + 0.5) / static_cast<double>(azimuth_count)) *
                                            p.rotation_period_s;
        const double utc = view.utc_s + (t - view.t_s);
        const double tod = std::fmod(utc, 86400.0);
        auto send = [&](const std::vector<std::uint8_t>& d) {
          if (u->udp) u->udp->send(d);
          if (u->pcap) {
            const double whole = std::floor(utc);
            u->pcap->write_udp({static_cast<std::uint32_t>(whole),
                                static_cast<std::uint32_t>(std::lround((utc - whole) * 1e6))},
                               u->source, u->destination, d);
          }
          ++u->datagrams;
          u->bytes += d.size();
        };
        if (s == 0) {
          cat::VideoSummary summary{{u->config.output.sac, u->config.output.sic},
                                    "Virtual Waterway radar " + u->config.id + "; " +
                                        (p.band == Band::kX ? "X" : "S") + " band; " +
                                        std::to_string(p.azimuths) + " ACP; " +
                                        std::to_string(p.range_cells) + " cells",
                                    tod};
          if (summary.text.size() > 255) summary.text.resize(255);
          send(cat::encode_video_summary(summary));
        }
        cat::Spoke spoke;
        spoke.source = {u->config.output.sac, u->config.output.sic};
        spoke.start_azimuth = cat::azimuth_from_acp(s, static_cast<std::uint32_t>(azimuth_count));
        spoke.end_azimuth = cat::azimuth_from_acp(s + 1, static_cast<std::uint32_t>(azimuth_count));
        spoke.start_range_cell = 0;
        spoke.cell_duration = p.cell_duration_fs();
        spoke.cell_duration_unit = cat::CellDurationUnit::kFemtoseconds;
        spoke.bits_per_cell = p.video_bits;
        spoke.cells = std::vector<std::uint8_t>(
            u->spokes.begin() + static_cast<std::ptrdiff_t>(i * cell_count),
            u->spokes.begin() + static_cast<std::ptrdiff_t>((i + 1) * cell_count));
        spoke.time_of_day_s = tod;
        const auto enc = cat::encode_video(spoke, u->sequence);
        u->sequence = enc.next_sequence_id;
        u->saturated += enc.saturated_cells;
        for (const auto& d : enc.datagrams) send(d);
      }
      u->emitted += n;
      if (picture && u->emitted % azimuth_count == 0) {
        const std::string png = (std::filesystem::path(setup_.out_dir) /
                                 ("radar_" + u->config.id + "_rev" + std::to_string(rev) + ".png"))
                                    .string();
        write_ppi_png(png, p, u->video.antenna_x_m(), u->video.antenna_y_m(), u->revolution_video,
                      world_->world(), markers, u->config.output.ppi_size_px,
                      u->video.true_north_grid_rad());
        ++u->pictures;
      }
    }
    if (u->processor) {
      u->processor->end_step(view.t_s, view.utc_s);
      if (listener_) {
        listener_->processed(u->config.id, p, view.t_s, u->video.antenna_x_m(),
                             u->video.antenna_y_m(), u->video.true_north_grid_rad(),
                             u->processor->step_plots(), u->processor->tracks());
      }
    }
  }
}

void RadarSystem::finish() {
  for (auto& u : units_) {
    if (u->pcap) u->pcap->close();
    if (u->processor) u->processor->finish();
  }
}

bool RadarSystem::out_of_order(const Unit& u, double t_s) const {
  const auto it = setup_.outages.find(u.config.id);
  if (it == setup_.outages.end()) return false;
  return std::any_of(it->second.begin(), it->second.end(), [&](const RadarOutage& o) {
    return t_s + 1e-9 >= o.start_s && t_s + 1e-9 < o.end_s;
  });
}

void RadarSystem::add_outages(const RadarOutages& outages) {
  for (const auto& [id, list] : outages) {
    auto& mine = setup_.outages[id];
    mine.insert(mine.end(), list.begin(), list.end());
  }
}

nlohmann::json RadarSystem::metrics() const {
  nlohmann::json radars = nlohmann::json::object();
  for (const auto& u : units_) {
    nlohmann::json m{
        {"spokes", u->emitted},
        {"revolutions", u->emitted / static_cast<std::uint64_t>(u->video.parameters().azimuths)},
        {"datagrams", u->datagrams},
        {"bytes", u->bytes},
        {"saturated_cells", u->saturated},
        {"static_cache_builds", u->video.counters().static_cache_builds},
        {"ghost_echoes", u->video.counters().ghost_echoes},
        {"parity_retries", u->video.counters().parity_retries},
        {"ppi_pictures", u->pictures},
        {"weather_changes", weather_changes_}};
    if (u->udp) {
      const auto c = u->udp->counters();
      m["udp_sent"] = c.sent_datagrams;
      m["udp_dropped"] = c.dropped();
    }
    if (u->processor) m["processing"] = u->processor->metrics();
    if (setup_.outages.count(u->config.id)) m["spokes_lost_to_failure"] = u->spokes_lost;
    radars[u->config.id] = m;
  }
  return {{"radars", radars}};
}

std::unique_ptr<vessel::StepObserver> build_radar_system(const nlohmann::json& section,
                                                         const std::string& file,
                                                         const std::string& base_directory,
                                                         const RadarSystemSetup& setup) {
  RadarSectionConfig cfg = read_radar_section(section, file, base_directory, setup.georeference);
  return std::make_unique<RadarSystem>(std::move(cfg), setup);
}

}  // namespace vw::radar

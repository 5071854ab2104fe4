#include "radar/radar_section.h"

#include <filesystem>
#include <map>

#include "core/config_error.h"
#include "core/json_object_reader.h"

namespace vw::radar {

namespace {

using core::ObjectReader;

// A position as net x/y or lat/lon (needs the net's georeference).
void read_position(ObjectReader& r, const core::NetGeoreference* geo, double& x, double& y) {
  const bool net = r.value().contains("x_m") || r.value().contains("y_m");
  const bool geo_pos = r.value().contains("lat_deg") || r.value().contains("lon_deg");
  if (net == geo_pos) r.fail(r.at("x_m"), "give either x_m/y_m (net frame) or lat_deg/lon_deg");
  if (net) {
    x = r.number("x_m");
    y = r.number("y_m");
    return;
  }
  const double lat = r.number("lat_deg"), lon = r.number("lon_deg");
  if (lat < -90 || lat > 90) r.fail(r.at("lat_deg"), "must be within −90…90");
  if (lon < -180 || lon > 180) r.fail(r.at("lon_deg"), "must be within −180…180");
  if (geo == nullptr) r.fail(r.at("lat_deg"), "the network has no projection", "use x_m/y_m");
  const core::NetPoint p = geo->to_net({lat, lon});
  x = p.x_m;
  y = p.y_m;
}

int integer(ObjectReader& r, const std::string& key, int fallback, int lo, int hi) {
  const double d = r.number(key, fallback);
  if (d != static_cast<int>(d) || d < lo || d > hi) {
    r.fail(r.at(key), "must be an integer within " + std::to_string(lo) + "…" + std::to_string(hi));
  }
  return static_cast<int>(d);
}

RadarOutputConfig read_output(ObjectReader& r, int index) {
  RadarOutputConfig o;
  o.sac = static_cast<std::uint8_t>(integer(r, "sac", 0, 0, 255));
  o.sic = static_cast<std::uint8_t>(integer(r, "sic", index + 1, 0, 255));
  if (const auto* u = r.optional("udp")) {
    if (u->is_boolean()) {
      o.udp = u->get<bool>();
    } else {
      ObjectReader ur(*u, r.file(), r.at("udp"));
      o.udp_host = ur.text("host", o.udp_host);
      o.udp_port = static_cast<std::uint16_t>(integer(ur, "port", 8600, 1, 65535));
      o.source_port = static_cast<std::uint16_t>(integer(ur, "source_port", 0, 0, 65535));
      ur.reject_unknown_keys();
    }
  }
  if (r.optional("pcap")) o.pcap_file = r.output_file("pcap", "");
  if (const auto* pr = r.optional("ppi_revolutions")) {
    if (!pr->is_array())
      r.fail(r.at("ppi_revolutions"), "must be an array of revolution numbers (0 = first)");
    for (std::size_t i = 0; i < pr->size(); ++i) {
      if (!(*pr)[i].is_number_unsigned())
        r.fail(r.at("ppi_revolutions") + "/" + std::to_string(i), "must be an integer ≥ 0");
      o.ppi_revolutions.push_back((*pr)[i].get<std::uint64_t>());
    }
  }
  o.ppi_size_px = integer(r, "ppi_size_px", 1024, 64, 8192);
  return o;
}

}  // namespace

RadarSectionConfig read_radar_section(const nlohmann::json& section, const std::string& file,
                                      const std::string& base_directory,
                                      const core::NetGeoreference* georeference) {
  RadarSectionConfig cfg;
  cfg.file = file;
  ObjectReader r(section, file, "/radar");
  const std::string world = r.text("world", "");
  if (!world.empty()) {
    const std::filesystem::path p(world);
    cfg.world_file = p.is_absolute() ? world : (std::filesystem::path(base_directory) / p).string();
    if (!std::filesystem::exists(cfg.world_file)) {
      r.fail(r.at("world"), "file not found: " + cfg.world_file,
             "a NAME.world.json written by enc2sumo");
    }
  }
  cfg.world.land_height_m = r.number("land_height_m", cfg.world.land_height_m);
  if (cfg.world.land_height_m < 0 || cfg.world.land_height_m > 500)
    r.fail(r.at("land_height_m"), "must be within 0…500 m");
  RadarParameters defaults;
  if (const auto* d = r.optional("defaults"))
    defaults = read_radar_parameters(*d, file, r.at("defaults"));

  if (const auto* e = r.optional("effects")) {
    ObjectReader er(*e, file, r.at("effects"));
    RadarEffects& fx = cfg.effects;
    fx.receiver_noise = er.boolean("receiver_noise", fx.receiver_noise);
    fx.sea_clutter = er.boolean("sea_clutter", fx.sea_clutter);
    if (er.value().contains("sea_state")) {
      fx.sea_state = er.number("sea_state");
      if (fx.sea_state < 0 || fx.sea_state > 6)
        er.fail(er.at("sea_state"), "must be within 0…6 (Douglas)");
      cfg.sea_state_given = true;
    }
    fx.side_lobes = er.boolean("side_lobes", fx.side_lobes);
    fx.multipath = er.boolean("multipath", fx.multipath);
    fx.mirror_reflectivity = er.number("mirror_reflectivity", fx.mirror_reflectivity);
    if (fx.mirror_reflectivity < 0 || fx.mirror_reflectivity > 1)
      er.fail(er.at("mirror_reflectivity"), "must be within 0…1");
    fx.land_backscatter_db = er.number("land_backscatter_db", fx.land_backscatter_db);
    fx.wall_backscatter_db = er.number("wall_backscatter_db", fx.wall_backscatter_db);
    if (const auto* rain = er.optional("rain_cells")) {
      if (!rain->is_array()) er.fail(er.at("rain_cells"), "must be an array");
      for (std::size_t i = 0; i < rain->size(); ++i) {
        ObjectReader rr((*rain)[i], file, er.at("rain_cells") + "/" + std::to_string(i));
        RainCell c;
        read_position(rr, georeference, c.x_m, c.y_m);
        c.radius_m = rr.positive("radius_m");
        c.rate_mm_h = rr.positive("rate_mm_h");
        if (c.rate_mm_h > 300) rr.fail(rr.at("rate_mm_h"), "must be ≤ 300 mm/h");
        rr.reject_unknown_keys();
        fx.rain.push_back(c);
      }
    }
    if (const auto* inter = er.optional("interferers")) {
      if (!inter->is_array()) er.fail(er.at("interferers"), "must be an array");
      for (std::size_t i = 0; i < inter->size(); ++i) {
        ObjectReader ir((*inter)[i], file, er.at("interferers") + "/" + std::to_string(i));
        Interferer f;
        read_position(ir, georeference, f.x_m, f.y_m);
        f.prf_hz = ir.positive("prf_hz");
        f.rotation_period_s = ir.number("rotation_period_s", f.rotation_period_s);
        if (f.rotation_period_s < 1 || f.rotation_period_s > 6)
          ir.fail(ir.at("rotation_period_s"), "must be within 1…6 s");
        f.level_db = ir.number("level_db", f.level_db);
        f.beam_deg = ir.number("beam_deg", f.beam_deg);
        if (f.beam_deg <= 0 || f.beam_deg > 10) ir.fail(ir.at("beam_deg"), "must be within 0…10°");
        f.pulse_cells = ir.number("pulse_cells", f.pulse_cells);
        ir.reject_unknown_keys();
        fx.interferers.push_back(f);
      }
    }
    er.reject_unknown_keys();
  }

  auto read_radar = [&](const nlohmann::json& j, const std::string& path, int index, bool site) {
    ObjectReader rr(j, file, path);
    RadarSiteConfig c;
    c.json_path = path;
    c.id = rr.name("id", "");
    if (site) {
      if (c.id.empty()) rr.fail(rr.at("id"), "is missing", "every radar site needs an id");
      read_position(rr, georeference, c.x_m, c.y_m);
    } else {
      c.vessel_id = rr.name("vessel_id", "");
      c.vessel_type = rr.name("vessel_type", "");
      if (c.vessel_id.empty() == c.vessel_type.empty()) {
        rr.fail(rr.at("vessel_id"), "give either vessel_id or vessel_type");
      }
      if (c.id.empty()) c.id = c.vessel_id.empty() ? c.vessel_type : c.vessel_id;
    }
    c.parameters = defaults;
    if (const auto* pj = rr.optional("parameters"))
      c.parameters = read_radar_parameters(*pj, file, rr.at("parameters"), defaults);
    c.output = read_output(rr, index);
    if (const auto* pj = rr.optional("processing"))
      c.processing = read_processing_config(*pj, file, rr.at("processing"));
    rr.reject_unknown_keys();
    return c;
  };
  int index = 0;
  if (const auto* s = r.optional("sites")) {
    if (!s->is_array()) r.fail(r.at("sites"), "must be an array of radar sites");
    for (std::size_t i = 0; i < s->size(); ++i) {
      cfg.sites.push_back(
          read_radar((*s)[i], r.at("sites") + "/" + std::to_string(i), index++, true));
    }
  }
  if (const auto* v = r.optional("vessels")) {
    if (!v->is_array()) r.fail(r.at("vessels"), "must be an array of vessel radars");
    for (std::size_t i = 0; i < v->size(); ++i) {
      cfg.vessel_radars.push_back(
          read_radar((*v)[i], r.at("vessels") + "/" + std::to_string(i), index++, false));
    }
  }
  // Ids name the radar's pictures, metrics and per-vessel pcaps: two radars with one id would
  // overwrite each other's outputs; the same holds for two radars writing one pcap file.
  std::map<std::string, std::string> id_paths, pcap_paths;
  for (const auto* list : {&cfg.sites, &cfg.vessel_radars}) {
    for (const auto& c : *list) {
      if (const auto [it, fresh] = id_paths.emplace(c.id, c.json_path); !fresh) {
        r.fail(c.json_path + "/id", "radar id '" + c.id + "' is used by " + it->second + " too",
               "give each radar its own \"id\": outputs are named after it");
      }
      // The video's pcap and the plots' pcap (CAT010) of each radar.
      for (const auto& [pcap, owner] :
           {std::pair{c.output.pcap_file, c.json_path},
            std::pair{c.processing.output.pcap_file, c.json_path + "/processing"}}) {
        if (pcap.empty()) continue;
        if (const auto [it, fresh] = pcap_paths.emplace(pcap, owner); !fresh) {
          r.fail(owner + "/pcap", "pcap file '" + pcap + "' is written by " + it->second + " too",
                 "give each radar its own pcap file");
        }
      }
    }
  }
  if (cfg.sites.empty() && cfg.vessel_radars.empty()) {
    r.fail("/radar", "has neither sites nor vessels", "add a radar site or a vessel radar");
  }
  r.reject_unknown_keys();
  return cfg;
}

}  // namespace vw::radar

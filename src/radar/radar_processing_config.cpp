#include "radar/radar_processing_config.h"

#include "core/json_object_reader.h"

namespace vw::radar {

namespace {

using core::ObjectReader;

int integer(ObjectReader& r, const std::string& key, int fallback, int lo, int hi) {
  const double d = r.number(key, fallback);
  if (d != static_cast<int>(d) || d < lo || d > hi) {
    r.fail(r.at(key), "must be an integer within " + std::to_string(lo) + "…" + std::to_string(hi));
  }
  return static_cast<int>(d);
}

}  // namespace

ProcessingConfig read_processing_config(const nlohmann::json& j, const std::string& file,
                                        const std::string& path) {
  ProcessingConfig c;
  ObjectReader r(j, file, path);
  const std::string mode = r.text("mode", "");
  if (mode == "video") {
    c.mode = ProcessingMode::kVideo;
  } else if (mode == "model") {
    c.mode = ProcessingMode::kModel;
  } else {
    r.fail(r.at("mode"), mode.empty() ? "is missing" : "'" + mode + "' is not a mode",
           "\"video\" (plots from the radar's video) or \"model\" (plots from the truth)");
  }
  if (const auto* cj = r.optional("cfar")) {
    ObjectReader cr(*cj, file, r.at("cfar"));
    c.cfar.guard_cells = integer(cr, "guard_cells", c.cfar.guard_cells, 0, 64);
    c.cfar.training_cells = integer(cr, "training_cells", c.cfar.training_cells, 1, 256);
    c.cfar.threshold_db =
        cr.in_range("threshold_db", c.cfar.threshold_db, 0.0, 60.0, "dB above the local mean");
    cr.reject_unknown_keys();
  }
  if (const auto* cj = r.optional("clusters")) {
    ObjectReader cr(*cj, file, r.at("clusters"));
    c.cluster.min_cells = integer(cr, "min_cells", c.cluster.min_cells, 1, 1000);
    c.cluster.max_cells = integer(cr, "max_cells", c.cluster.max_cells, 1, 10000000);
    if (c.cluster.max_cells < c.cluster.min_cells)
      cr.fail(cr.at("max_cells"), "is below min_cells");
    c.cluster.min_beam_fraction = cr.in_range("min_beam_fraction", c.cluster.min_beam_fraction, 0.0,
                                              10.0, "of the beam width Θ");
    c.cluster.min_range_m =
        cr.in_range("min_range_m", c.cluster.min_range_m, 0.0, 100000.0, "metres");
    c.cluster.max_extent_m =
        cr.in_range("max_extent_m", c.cluster.max_extent_m, 1.0, 100000.0, "metres");
    cr.reject_unknown_keys();
  }
  if (const auto* lj = r.optional("land_mask")) {
    if (lj->is_boolean()) {
      c.land_mask.enabled = lj->get<bool>();
    } else {
      ObjectReader lr(*lj, file, r.at("land_mask"));
      c.land_mask.enabled = lr.boolean("enabled", c.land_mask.enabled);
      c.land_mask.margin_m =
          lr.in_range("margin_m", c.land_mask.margin_m, 0.0, 5000.0, "metres each side in range");
      c.land_mask.azimuth_margin_beams =
          lr.in_range("azimuth_margin_beams", c.land_mask.azimuth_margin_beams, 0.0, 20.0,
                      "horizontal beam widths each side");
      c.land_mask.structures = lr.boolean("structures", c.land_mask.structures);
      lr.reject_unknown_keys();
    }
  }
  if (const auto* fj = r.optional("fixed_targets")) {
    if (fj->is_boolean()) {
      c.fixed_targets.enabled = fj->get<bool>();
    } else {
      ObjectReader fr(*fj, file, r.at("fixed_targets"));
      c.fixed_targets.enabled = fr.boolean("enabled", c.fixed_targets.enabled);
      c.fixed_targets.margin_m = fr.in_range("margin_m", c.fixed_targets.margin_m, 0.0, 5000.0,
                                             "metres each side of the echo in range");
      c.fixed_targets.azimuth_margin_beams =
          fr.in_range("azimuth_margin_beams", c.fixed_targets.azimuth_margin_beams, 0.0, 20.0,
                      "horizontal beam widths each side");
      fr.reject_unknown_keys();
    }
  }
  if (const auto* mj = r.optional("model")) {
    ObjectReader mr(*mj, file, r.at("model"));
    c.model.false_alarm_probability = mr.in_range(
        "false_alarm_probability", c.model.false_alarm_probability, 1e-12, 0.1, "per cell");
    c.model.clutter_false_alarm_probability =
        mr.in_range("clutter_false_alarm_probability", c.model.clutter_false_alarm_probability, 0.0,
                    0.1, "per clutter cell");
    mr.reject_unknown_keys();
  }
  if (const auto* tj = r.optional("tracker")) {
    ObjectReader tr(*tj, file, r.at("tracker"));
    TrackerSettings& t = c.tracker;
    t.acceleration_sigma_mps2 = tr.in_range("acceleration_sigma_mps2", t.acceleration_sigma_mps2,
                                            1e-4, 10.0, "m/s² (manoeuvres of vessels)");
    t.gate_chi2 = tr.in_range("gate_chi2", t.gate_chi2, 1.0, 100.0, "χ² with 2 dof");
    t.initial_speed_sigma_mps =
        tr.in_range("initial_speed_sigma_mps", t.initial_speed_sigma_mps, 0.1, 100.0, "m/s");
    t.confirm_hits = integer(tr, "confirm_hits", t.confirm_hits, 1, 20);
    t.confirm_scans = integer(tr, "confirm_scans", t.confirm_scans, 1, 20);
    if (t.confirm_scans < t.confirm_hits)
      tr.fail(tr.at("confirm_scans"), "is below confirm_hits", "M of N needs N ≥ M");
    t.delete_misses = integer(tr, "delete_misses", t.delete_misses, 1, 100);
    tr.reject_unknown_keys();
  }
  ProcessingOutputConfig& o = c.output;
  if (const auto* u = r.optional("udp")) {
    if (u->is_boolean()) {
      o.udp = u->get<bool>();
    } else {
      ObjectReader ur(*u, file, r.at("udp"));
      o.udp_host = ur.text("host", o.udp_host);
      o.udp_port = static_cast<std::uint16_t>(integer(ur, "port", o.udp_port, 1, 65535));
      o.source_port = static_cast<std::uint16_t>(integer(ur, "source_port", 0, 0, 65535));
      ur.reject_unknown_keys();
    }
  }
  if (const auto* u = r.optional("nmea_udp")) {
    if (u->is_boolean()) {
      o.nmea_udp = u->get<bool>();
    } else {
      ObjectReader ur(*u, file, r.at("nmea_udp"));
      o.nmea_udp = true;
      o.nmea_udp_host = ur.text("host", o.nmea_udp_host);
      o.nmea_udp_port = static_cast<std::uint16_t>(integer(ur, "port", o.nmea_udp_port, 1, 65535));
      o.nmea_udp_bind_address = ur.text("bind_address", o.nmea_udp_bind_address);
      ur.reject_unknown_keys();
    }
  }
  if (r.optional("pcap")) o.pcap_file = r.output_file("pcap", "");
  if (r.optional("tracks_csv")) o.tracks_csv = r.output_file("tracks_csv", "");
  if (r.optional("nmea_log")) o.nmea_log = r.output_file("nmea_log", "");
  o.send_plots = r.boolean("send_plots", o.send_plots);
  r.reject_unknown_keys();
  return c;
}

}  // namespace vw::radar

#include "sensors/gps_receiver.h"

#include <cmath>

#include "core/angles.h"
#include "protocols/nmea0183.h"
#include "world/magnetic_variation.h"

namespace vw::sensors {
namespace nmea = protocols::nmea;

namespace {

// docs/sensors.md explains every number and its source.
constexpr GpsGradeModel kGrades[] = {
    {"standard", 2.0, 600.0, 0.5, 0.05, 1, 'A', 1.0},
    {"dgps", 0.7, 120.0, 0.3, 0.03, 2, 'D', 0.9},
    {"pdgps", 0.25, 60.0, 0.1, 0.02, 5, 'F', 0.8},
    {"cpdgps", 0.02, 30.0, 0.01, 0.01, 4, 'R', 0.7},
};

}  // namespace

const GpsGradeModel& gps_grade(GpsGrade g) { return kGrades[static_cast<int>(g)]; }

bool parse_gps_grade(const std::string& name, GpsGrade& grade) {
  for (int i = 0; i < 4; ++i) {
    if (name == kGrades[i].name) {
      grade = static_cast<GpsGrade>(i);
      return true;
    }
  }
  return false;
}

const std::vector<std::string>& GpsReceiver::channel_names() {
  static const std::vector<std::string> c{"x_m", "y_m", "ve_mps", "vn_mps"};
  return c;
}

GpsReceiver::GpsReceiver(SensorCommon common, std::vector<ChannelErrorConfig> errors,
                         core::RandomStream rng, GpsParameters p)
    : Sensor(std::move(common), channel_names(), std::move(errors), rng), p_(p) {}

void GpsReceiver::truth_values(const Truth& t, const SensorWorld& w, double* v) {
  const core::NetPoint a = mount_point(t.state, p_.antenna_forward_m, p_.antenna_starboard_m);
  v[0] = a.x_m;
  v[1] = a.y_m;
  // Velocity east and north of true north: the course over ground (RMC, VTG) is true.
  const double gamma = north_.true_north_grid_rad(w.view ? w.view->georeference : nullptr, a);
  const core::EastNorth ground =
      core::grid_to_true({t.state.ground_east_mps, t.state.ground_north_mps}, gamma);
  v[2] = ground.east;
  v[3] = ground.north;
}

void GpsReceiver::encode(const Truth& t, const SensorWorld& w, const double* m, bool valid,
                         SampleSentences& out) {
  const GpsGradeModel& g = gps_grade(p_.grade);
  const auto mode =
      valid ? static_cast<nmea::ModeIndicator>(g.mode) : nmea::ModeIndicator::kNotValid;
  std::optional<core::GeoPoint> pos;
  std::optional<double> sog_kn, cog_deg;
  if (valid && w.view->georeference) pos = frame_.to_geo(*w.view->georeference, {m[0], m[1]});
  if (valid) {
    sog_kn = core::mps_to_kn(std::hypot(m[2], m[3]));
    cog_deg = core::rad_to_deg(core::heading_of_rad(m[2], m[3]));
  }
  const bool fix = pos.has_value();
  // Magnetic fields: the variation at the fix (docs/frames.md, "Magnetic"); empty without one.
  std::optional<double> variation_deg, cog_magnetic_deg;
  if (fix && w.magnetic_variation) {
    variation_deg =
        w.magnetic_variation->variation_deg({m[0], m[1]}, world::decimal_year_of_utc(t.utc_s));
  }
  if (variation_deg && cog_deg) cog_magnetic_deg = core::wrap_360(*cog_deg - *variation_deg);
  for (const auto& f : common().sentences) {
    if (f == "GGA") {
      nmea::GgaData d;
      d.utc_s = t.utc_s;
      d.position = pos;
      d.quality = fix ? g.gga_quality : 0;
      if (fix) {
        d.satellites_used = p_.satellites;
        d.hdop = g.hdop;
        d.altitude_msl_m = p_.antenna_height_m;
        d.geoid_separation_m = 0.0;
        if (g.gga_quality != 1) {
          d.dgps_age_s = 2.0;
          d.dgps_station_id = p_.dgps_station_id;
        }
      } else {
        d.satellites_used = 0;
      }
      out.emit(nmea::encode_gga(d, out.buffer, common().talker));
    } else if (f == "RMC") {
      out.emit(nmea::encode_rmc({t.utc_s, fix, pos, sog_kn, cog_deg, variation_deg,
                                 fix ? mode : nmea::ModeIndicator::kNotValid},
                                out.buffer, common().talker));
    } else if (f == "VTG") {
      out.emit(nmea::encode_vtg({cog_deg, cog_magnetic_deg, sog_kn, true, mode}, out.buffer,
                                common().talker));
    } else if (f == "GLL") {
      out.emit(nmea::encode_gll({t.utc_s, pos, fix, fix ? mode : nmea::ModeIndicator::kNotValid},
                                out.buffer, common().talker));
    } else if (f == "ZDA") {
      out.emit(nmea::encode_zda({t.utc_s, 0, 0}, out.buffer, common().talker));
    }
  }
}

std::unique_ptr<Sensor> build_gps(core::ObjectReader& r, const SensorBuild& b) {
  GpsParameters p;
  const std::string grade = r.text("grade", "standard");
  if (!parse_gps_grade(grade, p.grade)) {
    r.fail(r.at("grade"), "unknown GPS grade '" + grade + "'",
           "one of standard, dgps, pdgps, cpdgps");
  }
  if (b.shore)
    r.fail(r.at("type"), "a GPS receiver belongs on a vessel",
           "shore stations carry distance meters");
  if (!b.georeferenced) {
    r.fail(r.at("type"), "a GPS receiver needs a geo-referenced SUMO network",
           "use a net with a <location projParameter=...> (the demo waterway has one)");
  }
  p.antenna_forward_m = mount_offset_m(r, "antenna_forward_m");
  p.antenna_starboard_m = mount_offset_m(r, "antenna_starboard_m");
  p.antenna_height_m = r.in_range("antenna_height_m", p.antenna_height_m, 0.0, 200.0,
                                  "metres above the waterline; masts are under 100 m");
  const double sats = r.number("satellites", p.satellites);
  if (sats < 4 || sats > 99 || sats != std::floor(sats))
    r.fail(r.at("satellites"), "must be a whole number 4..99");
  p.satellites = static_cast<int>(sats);
  const double station = r.number("dgps_station_id", 0);
  if (station < 0 || station > 1023 || station != std::floor(station))
    r.fail(r.at("dgps_station_id"), "must be a whole number 0..1023");
  p.dgps_station_id = static_cast<int>(station);
  const auto& channels = GpsReceiver::channel_names();
  SensorCommon c = b.read_common(
      r, {1.0, "GP", {"GGA", "RMC", "VTG", "ZDA"}, {"GGA", "RMC", "VTG", "GLL", "ZDA"}}, channels);
  const GpsGradeModel& g = gps_grade(p.grade);
  ChannelErrorConfig pos;
  pos.gm_sigma = g.gm_sigma_m;
  pos.gm_tau_s = g.gm_tau_s;
  pos.noise_sigma = g.noise_sigma_m;
  ChannelErrorConfig vel;
  vel.noise_sigma = g.velocity_sigma_mps;
  auto errors = b.read_errors(r, channels, {pos, pos, vel, vel});
  return std::make_unique<GpsReceiver>(std::move(c), std::move(errors), b.rng(), p);
}

}  // namespace vw::sensors

// Every sentence the navigation sensors write, parsed by an independent decoder (pynmea2,
// checksum verified), with the decoded values equal to the truth within each sensor's error
// budget. The vessel sails a known straight course on the demo net's geo-reference.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/angles.h"
#include "core/geodesy.h"
#include "navigation_test_util.h"
#include "sensors/depth_lookup.h"
#include "sensors/ray_world.h"

using namespace vw::sensors;
using namespace vw::sensors::test;
using Json = nlohmann::json;

namespace {

const char* const kDecoder = R"(
import json, sys, pynmea2
for line in open(sys.argv[1], newline=''):
    line = line.strip()
    try:
        m = pynmea2.parse(line, check=True)
    except pynmea2.SentenceTypeError:
        # pynmea2 lacks THS: check the checksum ourselves and hand over the raw fields.
        body, cs = line[1:].split('*')
        assert pynmea2.NMEASentence.checksum(body) == int(cs, 16), line
        f = body.split(',')
        out = {'talker': f[0][:2], 'type': f[0][2:], 'data': f[1:]}
        if out['type'] == 'THS' and f[1]:
            out['heading'] = float(f[1])
        print(json.dumps(out))
        continue
    out = {'talker': getattr(m, 'talker', ''), 'type': getattr(m, 'sentence_type', ''), 'data': m.data}
    if isinstance(m, pynmea2.ProprietarySentence):
        out['type'] = 'P'
        out['talker'] = m.manufacturer
    for a in ('latitude', 'longitude'):
        try:
            out[a] = getattr(m, a)
        except Exception:
            pass
    for a in ('heading', 'rate_of_turn', 'spd_over_grnd', 'true_track', 'rsa_starboard', 'depth',
              'depth_meters', 'offset', 'water_speed_knots', 'spd_over_grnd_kts', 'true_track', 'lon_water_spd', 'trans_water_spd',
              'lon_grnd_spd', 'trans_grnd_spd', 'gps_qual'):
        if hasattr(m, a):
            v = getattr(m, a)
            try:
                out[a] = float(v)
            except (TypeError, ValueError):
                out[a] = None
    print(json.dumps(out))
)";

}  // namespace

TEST(NavigationSentences, Pynmea2DecodesEverySentenceWithinTheErrorBudget) {
  const auto location =
      vw::core::read_net_location(std::string(VW_SOURCE_DIR) + "/sumo_net/demo/demo.net.xml");
  const vw::core::NetGeoreference geo(location);
  const std::vector<std::string> entries = {
      R"({"type": "gps", "grade": "dgps", "sentences": ["GGA", "RMC", "VTG", "GLL", "ZDA"]})",
      R"({"type": "angular_gps", "rate_hz": 2})",
      R"({"type": "gyro_compass", "rate_hz": 2, "sentences": ["HDT", "THS", "ROT"]})",
      R"({"type": "rate_gyro", "rate_hz": 1})",
      R"({"type": "rudder_indicator", "rate_hz": 1})",
      R"({"type": "speed_log"})",
      R"({"type": "depth_sounder"})",
      R"({"type": "laser_distance", "id": "bow", "bearing_deg": 0, "forward_m": 50, "max_range_m": 1000})"};
  std::vector<std::unique_ptr<Sensor>> sensors;
  for (std::size_t i = 0; i < entries.size(); ++i)
    sensors.push_back(sensor_from(entries[i], true, 3, "own/" + std::to_string(i)));

  ConstantDepth depth(8.0);
  SegmentGrid quay(std::vector<Segment>{Segment{{-5000, 3000}, {5000, 3000}}});
  RayWorld rays(&quay);
  OneVesselWorld w;
  w.geo = &geo;
  w.depth = &depth;
  w.rays = &rays;
  w.state.x_m = 2000.0;
  w.state.y_m = 2500.0;
  w.state.heading_rad = 0.0;  // due north at 4 m/s, rudder 5° to starboard, ROT 0
  w.state.speed_mps = 4.0;
  w.state.ground_north_mps = 4.0;
  w.state.rudder_rad = vw::core::deg_to_rad(5.0);
  CapturingSink sink;
  std::string all;
  std::vector<double> y_at;  // truth y at each GPS fix
  for (int i = 0; i < 60; ++i) {
    sink.sentences.clear();
    w.t_s += 1.0;
    w.state.y_m += 4.0;
    rays.update(w.view());
    const auto v = w.view();
    SensorWorld sw{&v, &depth, &rays};
    for (auto& s : sensors) s->on_step(Platform{w.id, &w.type, &w.state}, sw, sink);
    for (const auto& s : sink.sentences) {
      all += s.text;
      EXPECT_LE(s.text.size(), 82u) << s.text;
    }
  }
  // Per process: CTest runs this executable's tests in parallel processes.
  const std::string prefix = ::testing::TempDir() + "/" + std::to_string(::getpid());
  const std::string nmea = prefix + "_vw_navigation_sentences.nmea";
  const std::string script = prefix + "_vw_navigation_decode.py";
  std::ofstream(nmea, std::ios::binary) << all;
  std::ofstream(script) << kDecoder;
  int status = 0;
  const std::string out = run("/usr/bin/python3 " + script + " " + nmea + " 2>&1", &status);
  ASSERT_EQ(status, 0) << out;

  std::map<std::string, int> count;
  std::istringstream lines(out);
  std::string line;
  const double lat_per_m = 1.0 / 111200.0;
  // Due north in the grid is 360° − γ from true north (γ ≈ 1.9° on the demo net).
  const double true_north_deg =
      vw::core::wrap_360(-vw::core::rad_to_deg(geo.true_north_grid_rad({2000.0, 2600.0})));
  const auto off_north = [&](double deg) {
    return std::fabs(
        vw::core::rad_to_deg(vw::core::wrap_pi(vw::core::deg_to_rad(deg - true_north_deg))));
  };
  const double y_end = w.state.y_m;
  while (std::getline(lines, line)) {
    SCOPED_TRACE(line);
    const Json d = Json::parse(line);
    const std::string key = d["talker"].get<std::string>() + d["type"].get<std::string>();
    ++count[key];
    if (key == "GPGGA" || key == "GPRMC" || key == "GPGLL") {
      // Within the last minute the vessel moved along x = 2000 from y = 2504 to y_end: the
      // fix is on that line within 5σ of DGPS.
      const auto on_line0 = geo.to_geo({2000.0, 2504.0}), on_line1 = geo.to_geo({2000.0, y_end});
      const double lat = d.at("latitude"), lon = d.at("longitude");
      EXPECT_GT(lat, on_line0.lat_deg - 5 * 0.76 * lat_per_m) << line;
      EXPECT_LT(lat, on_line1.lat_deg + 5 * 0.76 * lat_per_m) << line;
      const double lon_mid = 0.5 * (on_line0.lon_deg + on_line1.lon_deg);
      EXPECT_NEAR(lon, lon_mid, 5 * 0.76 * lat_per_m / std::cos(vw::core::deg_to_rad(lat)) + 1e-5)
          << line;
    }
    if (key == "GPGGA") {
      EXPECT_EQ(d.at("gps_qual"), 2.0);
    }
    if (key == "GPRMC") {
      EXPECT_NEAR(d.at("spd_over_grnd").get<double>(), vw::core::mps_to_kn(4.0), 0.35);
    }
    if (key == "GPVTG") {
      EXPECT_NEAR(d.at("spd_over_grnd_kts").get<double>(), vw::core::mps_to_kn(4.0), 0.35);
      const double cog = d.at("true_track");
      EXPECT_LT(off_north(cog), 3.0);  // 5σ of 0.03 m/s across 4 m/s ≈ 2.1°
    }
    if (key == "GPHDT" || key == "HEHDT" || key == "GPTHS" || key == "HETHS") {
      const double h = d.at("heading");
      EXPECT_LT(off_north(h), 2.0) << line;  // grid north within 5σ of either compass
    }
    if (key == "HEROT" || key == "TIROT") {
      EXPECT_NEAR(d.at("rate_of_turn").get<double>(), 0.0, 5.0) << line;
    }
    if (key == "AGRSA") {
      EXPECT_NEAR(d.at("rsa_starboard").get<double>(), 5.0, 1.0) << line;
    }
    if (key == "VDVBW") {
      EXPECT_NEAR(d.at("lon_water_spd").get<double>(), vw::core::mps_to_kn(4.0), 0.6) << line;
      EXPECT_NEAR(d.at("trans_grnd_spd").get<double>(), 0.0, 0.6) << line;
    }
    if (key == "VDVHW") {
      EXPECT_NEAR(d.at("water_speed_knots").get<double>(), vw::core::mps_to_kn(4.0), 0.6) << line;
    }
    if (key == "SDDBT") {
      EXPECT_NEAR(d.at("depth_meters").get<double>(), 8.0 - 3.0, 0.55) << line;
    }
    if (key == "SDDPT") {
      EXPECT_NEAR(d.at("depth").get<double>(), 5.0, 0.55) << line;
      EXPECT_NEAR(d.at("offset").get<double>(), 0.0, 1e-9) << line;
    }
    if (d["type"] == "P") {
      // pynmea2 splits "$PVWWDST" into manufacturer VWW and data DST, id, kind, bearing, range,
      // status.
      const auto& f = d["data"];
      ASSERT_EQ(f.size(), 6u) << line;
      EXPECT_EQ(d["talker"], "VWW");
      EXPECT_EQ(f[0], "DST");
      EXPECT_EQ(f[1], "bow");
      EXPECT_EQ(f[5], "A");
      // The bow (50 m ahead) sailed from y = 2504 to y_end towards the quay at y = 3000; 5σ = 0.1
      // m.
      const double range = std::stod(f[4].get<std::string>());
      EXPECT_GE(range, 3000.0 - y_end - 50.0 - 4.0 - 0.1) << line;  // up to one step of 4 m older
      EXPECT_LE(range, 3000.0 - 2500.0 - 50.0 + 0.1) << line;
    }
  }
  EXPECT_EQ(count["GPGGA"], 60);
  EXPECT_EQ(count["GPRMC"], 60);
  EXPECT_EQ(count["GPVTG"], 60);
  EXPECT_EQ(count["GPGLL"], 60);
  EXPECT_EQ(count["GPZDA"], 60);
  EXPECT_GE(count["GPHDT"], 119);
  EXPECT_GE(count["HETHS"], 119);
  EXPECT_GE(count["HEROT"], 119);
  EXPECT_EQ(count["TIROT"], 60);
  EXPECT_EQ(count["AGRSA"], 60);
  EXPECT_EQ(count["VDVBW"], 60);
  EXPECT_EQ(count["SDDPT"], 60);
  EXPECT_EQ(count["VWWP"], 591);  // 10 Hz: t = 1.0, 1.1, ... 60.0
}

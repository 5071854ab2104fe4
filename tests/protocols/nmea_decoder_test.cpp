// Our NMEA 0183 sentences parsed by an independent decoder, pynmea2 (python3-nmea2): checksum
// verified (check=True), and every decoded field equal to the input within its resolution.
// gpsdecode only decodes AIS/RTCM payloads (it prints nothing for NMEA 0183 sentences), so the
// NMEA side is checked with pynmea2 only.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ais_nmea_test_util.h"
#include "protocols/nmea0183.h"

using namespace vw::protocols::nmea;
using vw::core::GeoPoint;
using vw::protocols::test::run_command;
using vw::protocols::test::split_lines;
using vw::protocols::test::unix_time;
using vw::protocols::test::write_temp_file;
using Json = nlohmann::json;

namespace {

double num(const Json& fields, const char* name) {
  return std::stod(fields.at(name).get<std::string>());
}

}  // namespace

TEST(NmeaDecoders, Pynmea2ParsesEveryTypedSentence) {
  const double t = unix_time(2026, 12, 13, 8, 30, 15.25);
  const GeoPoint p{38.993412, -76.381234};
  const std::vector<std::string> sentences = {
      encode_gga({t, p, 2, 9, 0.9, 12.3, -33.1, 3.0, 123}),
      encode_rmc({t, true, p, 7.4, 359.2, -11.2, ModeIndicator::kDifferential}),
      encode_vtg({45.0, 56.0, 7.4, true, ModeIndicator::kAutonomous}),
      encode_gll({t, p, true, ModeIndicator::kAutonomous}, talker::kGnss),
      encode_zda({t, -5, -30}),
      encode_hdt({271.3}),
      encode_ths({12.3, 'A'}),
      encode_rot({-35.2, true}),
      encode_rsa({-12.5, 3.0}),
      encode_vbw({7.1, -0.2, true, 7.3, -0.4, true, std::nullopt, true, std::nullopt, true}),
      encode_vhw({123.4, 120.1, 7.1}),
      encode_dbt({12.34}),
      encode_dpt({12.34, -1.2, std::nullopt}),
  };
  std::string all;
  for (const auto& s : sentences) all += s;
  const std::string path = write_temp_file("vw_nmea_pynmea2.nmea", all);
  const std::string script =
      "import pynmea2, json, sys\n"
      "for line in open(sys.argv[1], newline=''):\n"
      "    line = line.strip()\n"
      "    try:\n"
      "        m = pynmea2.parse(line, check=True)\n"
      "    except pynmea2.SentenceTypeError:\n"
      "        body, cs = line[1:].split('*')\n"
      "        assert pynmea2.NMEASentence.checksum(body) == int(cs, 16)\n"
      "        f = body.split(',')\n"
      "        print(json.dumps({'talker': f[0][:2], 'type': f[0][2:], 'data': f[1:]}))\n"
      "        continue\n"
      "    names = [f[1] for f in getattr(m, 'fields', [])]\n"
      "    out = {'talker': m.talker, 'type': m.sentence_type,\n"
      "           'fields': dict(zip(names, m.data)), 'data': m.data}\n"
      "    for a in ('latitude', 'longitude'):\n"
      "        if hasattr(m, a) and names and 'lat' in names: out[a] = getattr(m, a)\n"
      "    if 'timestamp' in names: out['time'] = m.timestamp.isoformat()\n"
      "    if 'datestamp' in names: out['date'] = m.datestamp.isoformat()\n"
      "    print(json.dumps(out))\n";
  const std::string spath = write_temp_file("vw_pynmea2_decode.py", script);
  int rc = 0;
  const std::string out = run_command("/usr/bin/python3 " + spath + " " + path + " 2>&1", &rc);
  ASSERT_EQ(rc, 0) << out;
  std::vector<Json> d;
  for (const auto& l : split_lines(out)) {
    if (!l.empty() && l[0] == '{') d.push_back(Json::parse(l));
  }
  ASSERT_EQ(d.size(), sentences.size()) << out;
  const double pos_tol = 0.5e-4 / 60.0 + 1e-12;  // half of 0.0001'

  const Json& gga = d[0];
  EXPECT_EQ(gga["talker"], "GP");
  EXPECT_EQ(gga["type"], "GGA");
  EXPECT_EQ(gga["time"], "08:30:15.250000");
  EXPECT_NEAR(gga["latitude"].get<double>(), p.lat_deg, pos_tol);
  EXPECT_NEAR(gga["longitude"].get<double>(), p.lon_deg, pos_tol);
  EXPECT_EQ(gga["fields"]["gps_qual"], "2");
  EXPECT_EQ(gga["fields"]["num_sats"], "09");
  EXPECT_NEAR(num(gga["fields"], "horizontal_dil"), 0.9, 1e-9);
  EXPECT_NEAR(num(gga["fields"], "altitude"), 12.3, 1e-9);
  EXPECT_NEAR(num(gga["fields"], "geo_sep"), -33.1, 1e-9);
  EXPECT_NEAR(num(gga["fields"], "age_gps_data"), 3.0, 1e-9);
  EXPECT_EQ(gga["fields"]["ref_station_id"], "0123");

  const Json& rmc = d[1];
  EXPECT_EQ(rmc["type"], "RMC");
  EXPECT_EQ(rmc["date"], "2026-12-13");
  EXPECT_EQ(rmc["time"], "08:30:15.250000");
  EXPECT_EQ(rmc["fields"]["status"], "A");
  EXPECT_NEAR(rmc["latitude"].get<double>(), p.lat_deg, pos_tol);
  EXPECT_NEAR(num(rmc["fields"], "spd_over_grnd"), 7.4, 1e-9);
  EXPECT_NEAR(num(rmc["fields"], "true_course"), 359.2, 1e-9);
  EXPECT_NEAR(num(rmc["fields"], "mag_variation"), 11.2, 1e-9);
  EXPECT_EQ(rmc["fields"]["mag_var_dir"], "W");

  const Json& vtg = d[2];
  EXPECT_NEAR(num(vtg["fields"], "true_track"), 45.0, 1e-9);
  EXPECT_NEAR(num(vtg["fields"], "mag_track"), 56.0, 1e-9);
  EXPECT_NEAR(num(vtg["fields"], "spd_over_grnd_kts"), 7.4, 1e-9);
  EXPECT_NEAR(num(vtg["fields"], "spd_over_grnd_kmph"), 7.4 * 1.852, 0.05);
  EXPECT_EQ(vtg["fields"]["faa_mode"], "A");

  const Json& gll = d[3];
  EXPECT_EQ(gll["talker"], "GN");
  EXPECT_NEAR(gll["longitude"].get<double>(), p.lon_deg, pos_tol);
  EXPECT_EQ(gll["time"], "08:30:15.250000");

  const Json& zda = d[4];
  EXPECT_EQ(zda["fields"]["day"], "13");
  EXPECT_EQ(zda["fields"]["month"], "12");
  EXPECT_EQ(zda["fields"]["year"], "2026");
  EXPECT_EQ(zda["fields"]["local_zone"], "-05");
  EXPECT_EQ(zda["fields"]["local_zone_minutes"], "30");

  EXPECT_EQ(d[5]["talker"], "HE");
  EXPECT_NEAR(num(d[5]["fields"], "heading"), 271.3, 1e-9);
  // pynmea2 has no THS class: the script checks the checksum with pynmea2's function.
  EXPECT_EQ(d[6]["type"], "THS");
  EXPECT_EQ(d[6]["data"][0], "12.3");
  EXPECT_EQ(d[6]["data"][1], "A");
  EXPECT_EQ(d[7]["talker"], "TI");
  EXPECT_NEAR(num(d[7]["fields"], "rate_of_turn"), -35.2, 1e-9);
  EXPECT_EQ(d[7]["fields"]["status"], "A");
  EXPECT_EQ(d[8]["talker"], "AG");
  EXPECT_NEAR(num(d[8]["fields"], "rsa_starboard"), -12.5, 1e-9);
  EXPECT_NEAR(num(d[8]["fields"], "rsa_port"), 3.0, 1e-9);
  EXPECT_EQ(d[8]["fields"]["rsa_port_status"], "A");
  EXPECT_EQ(d[9]["talker"], "VW");
  EXPECT_NEAR(num(d[9]["fields"], "lon_water_spd"), 7.1, 1e-9);
  EXPECT_NEAR(num(d[9]["fields"], "trans_water_spd"), -0.2, 1e-9);
  EXPECT_NEAR(num(d[9]["fields"], "lon_grnd_spd"), 7.3, 1e-9);
  EXPECT_NEAR(num(d[9]["fields"], "trans_grnd_spd"), -0.4, 1e-9);
  EXPECT_EQ(d[9]["fields"]["data_validity_grnd_spd"], "A");
  EXPECT_NEAR(num(d[10]["fields"], "heading_true"), 123.4, 1e-9);
  EXPECT_NEAR(num(d[10]["fields"], "heading_magnetic"), 120.1, 1e-9);
  EXPECT_NEAR(num(d[10]["fields"], "water_speed_knots"), 7.1, 1e-9);
  EXPECT_NEAR(num(d[10]["fields"], "water_speed_km"), 7.1 * 1.852, 0.05);
  EXPECT_EQ(d[11]["talker"], "SD");
  EXPECT_NEAR(num(d[11]["fields"], "depth_meters"), 12.34, 0.05);
  EXPECT_NEAR(num(d[11]["fields"], "depth_feet"), 12.34 / 0.3048, 0.05);
  EXPECT_NEAR(num(d[11]["fields"], "depth_fathoms"), 12.34 / 1.8288, 0.05);
  EXPECT_NEAR(num(d[12]["fields"], "depth"), 12.34, 0.05);
  EXPECT_NEAR(num(d[12]["fields"], "offset"), -1.2, 1e-9);
}

// TTM and TLL (ARPA targets) against their field layout and through an independent decoder,
// pynmea2 (python3-nmea2): checksum verified, every field equal to the input within its
// resolution.
#include "protocols/nmea_arpa.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ais_nmea_test_util.h"

using namespace vw::protocols::nmea;
using vw::protocols::test::run_command;
using vw::protocols::test::split_lines;
using vw::protocols::test::unix_time;
using vw::protocols::test::write_temp_file;
using Json = nlohmann::json;

TEST(NmeaArpa, TtmFieldsInOrder) {
  TtmData d;
  d.target_number = 7;
  d.distance_nm = 1.234;
  d.bearing_true_deg = 45.06;
  d.speed_kn = 12.34;
  d.course_true_deg = 359.96;  // rounds to 360: written 0.0
  d.cpa_nm = 0.5;
  d.tcpa_min = -3.31;
  d.utc_s = unix_time(2026, 12, 17, 9, 5, 7.5);
  const std::string s = encode_ttm(d);
  EXPECT_EQ(s.substr(0, s.find('*') + 1),
            "$RATTM,07,1.23,45.1,T,12.3,0.0,T,0.50,-3.3,N,,T,,090507.50,A*");
  d.target_number = 100;
  EXPECT_THROW(encode_ttm(d), NmeaError);
}

TEST(NmeaArpa, Pynmea2DecodesTtmAndTll) {
  const double t = unix_time(2026, 12, 17, 9, 5, 7.25);
  TtmData ttm;
  ttm.target_number = 42;
  ttm.distance_nm = 3.21;
  ttm.bearing_true_deg = 271.3;
  ttm.speed_kn = 8.7;
  ttm.course_true_deg = 123.4;
  ttm.cpa_nm = 0.25;
  ttm.tcpa_min = 12.5;
  ttm.status = TargetStatus::kLost;
  ttm.utc_s = t;
  TllData tll;
  tll.target_number = 42;
  tll.position = {38.993412, -76.381234};
  tll.utc_s = t;
  tll.status = TargetStatus::kTracking;
  const std::string path = write_temp_file("vw_arpa.nmea", encode_ttm(ttm) + encode_tll(tll));
  const std::string script =
      "import pynmea2, json, sys\n"
      "for line in open(sys.argv[1], newline=''):\n"
      "    m = pynmea2.parse(line.strip(), check=True)\n"
      "    out = {'type': m.sentence_type, 'talker': m.talker,\n"
      "           'fields': {f[1]: getattr(m, f[1]) for f in m.fields}}\n"
      "    out['fields']['timestamp'] = m.timestamp.isoformat()\n"
      "    if m.sentence_type == 'TLL': out['lat'], out['lon'] = m.latitude, m.longitude\n"
      "    print(json.dumps(out, default=str))\n";
  const std::string spath = write_temp_file("vw_arpa_decode.py", script);
  int rc = 0;
  const std::string out = run_command("/usr/bin/python3 " + spath + " " + path + " 2>&1", &rc);
  ASSERT_EQ(rc, 0) << out;
  std::vector<Json> d;
  for (const auto& l : split_lines(out))
    if (!l.empty() && l[0] == '{') d.push_back(Json::parse(l));
  ASSERT_EQ(d.size(), 2u) << out;
  const Json& a = d[0]["fields"];
  EXPECT_EQ(d[0]["type"], "TTM");
  EXPECT_EQ(d[0]["talker"], "RA");
  EXPECT_EQ(a["target_number"], 42);
  EXPECT_NEAR(std::stod(a["distance"].get<std::string>()), 3.21, 0.005);
  EXPECT_NEAR(std::stod(a["bearing"].get<std::string>()), 271.3, 0.05);
  EXPECT_EQ(a["brg_ref"], "T");
  EXPECT_NEAR(std::stod(a["speed"].get<std::string>()), 8.7, 0.05);
  EXPECT_NEAR(std::stod(a["cog"].get<std::string>()), 123.4, 0.05);
  EXPECT_NEAR(std::stod(a["dist_cpa"].get<std::string>()), 0.25, 0.005);
  EXPECT_NEAR(std::stod(a["time_cpa"].get<std::string>()), 12.5, 0.05);
  EXPECT_EQ(a["dist_unit"], "N");
  EXPECT_EQ(a["status"], "L");
  EXPECT_EQ(a["acquisition"], "A");
  EXPECT_EQ(a["timestamp"], "09:05:07.250000");
  const Json& b = d[1]["fields"];
  EXPECT_EQ(d[1]["type"], "TLL");
  EXPECT_EQ(b["target_number"], 42);
  EXPECT_NEAR(d[1]["lat"].get<double>(), 38.993412, 1e-6);
  EXPECT_NEAR(d[1]["lon"].get<double>(), -76.381234, 1e-6);
  EXPECT_EQ(b["target_status"], "T");
  EXPECT_EQ(b["timestamp"], "09:05:07.250000");
}

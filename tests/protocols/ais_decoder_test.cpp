// Our AIS sentences decoded by the real, independent decoders: gpsd's gpsdecode (JSON) and
// libais (python3-ais). Every decoded value must equal the input within the field resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "ais_nmea_test_util.h"
#include "protocols/ais_messages.h"

using namespace vw::protocols::ais;
using vw::core::GeoPoint;
using vw::protocols::test::run_command;
using vw::protocols::test::split_lines;
using vw::protocols::test::unix_time;
using vw::protocols::test::write_temp_file;
using Json = nlohmann::json;

namespace {

constexpr double kPosTol = 0.5 / 600000.0 + 1e-6;  // half a step + gpsd's 6-decimal print

struct Fixture {
  PositionReportA a1, a3;
  BaseStationReport bs;
  StaticVoyageData sv;
  ClassBPositionReport b18;
  ExtendedClassBPositionReport b19;
  StaticDataReportA s24a;
  StaticDataReportB s24b;
  AidToNavigationReport aton;
  std::string sentences;  // all of them, in this order

  Fixture() {
    a1.message_type = 1;
    a1.mmsi = 244660123;
    a1.nav_status = NavStatus::kUnderWayUsingEngine;
    a1.rot_deg_per_min = 10.0;
    a1.sog_kn = 12.34;
    a1.position_accuracy_high = true;
    a1.position = GeoPoint{52.123456, 4.987654};
    a1.cog_deg = 123.45;
    a1.heading_deg = 122.0;
    a1.utc_second = 17;
    a1.special_manoeuvre = 1;
    a1.raim = true;
    a1.sotdma = {SyncState::kUtcDirect, 1, 0, 0, 13, 45, 0};

    a3.message_type = 3;
    a3.repeat = 1;
    a3.mmsi = 211234560;
    a3.nav_status = NavStatus::kMoored;
    a3.position = GeoPoint{-33.8675, 151.2070};
    a3.itdma = {SyncState::kBaseStation, 1000, 2, true};

    bs.mmsi = 2442000;
    bs.utc = ais_utc_from_unix(unix_time(2026, 12, 13, 8, 30, 15.7));
    bs.position_accuracy_high = true;
    bs.position = GeoPoint{51.9, 4.4};
    bs.epfd = Epfd::kSurveyed;
    bs.sotdma = {SyncState::kUtcDirect, 3, 12, 0, 0, 0, 0};

    sv.mmsi = 244660123;
    sv.ais_version = 2;
    sv.imo = 9123456;
    sv.callsign = "PD1234";
    sv.name = "VIRTUAL WATERWAY";
    sv.ship_type = 79;
    sv.dimensions = {100.0, 35.0, 6.0, 5.4};
    sv.epfd = Epfd::kGps;
    sv.eta = {12, 24, 18, 30};
    sv.draught_m = 3.47;
    sv.destination = "ROTTERDAM";

    b18.mmsi = 244123456;
    b18.sog_kn = 5.56;
    b18.position = GeoPoint{52.0001, 5.0002};
    b18.cog_deg = 270.1;
    b18.heading_deg = 271.0;
    b18.utc_second = 33;
    b18.has_display = true;
    b18.accepts_message_22 = true;

    b19.mmsi = 244123457;
    b19.sog_kn = 3.2;
    b19.position = GeoPoint{52.37, 4.89};
    b19.cog_deg = 10.0;
    b19.utc_second = 5;
    b19.name = "SAILOR";
    b19.ship_type = 37;
    b19.dimensions = {8, 2, 1, 2};
    b19.epfd = Epfd::kGps;

    s24a.mmsi = 244123458;
    s24a.name = "SAILOR II";
    s24b.mmsi = 244123458;
    s24b.ship_type = 37;
    s24b.vendor_id = "VWS";
    s24b.unit_model = 3;
    s24b.serial_number = 12345;
    s24b.callsign = "PB9999";
    s24b.dimensions = {10, 3, 2, 2};

    aton.mmsi = 992446001;
    aton.aid_type = 20;
    aton.name = "VW CARDINAL NORTH BUOY EXT 1";  // 28 characters: uses the extension
    aton.position = GeoPoint{51.95, 4.05};
    aton.dimensions = {1, 1, 1, 1};
    aton.epfd = Epfd::kSurveyed;
    aton.utc_second = 20;
    aton.virtual_aid = true;

    VdmEncoder enc;
    for (const Bits& b :
         {encode_position_report_a(a1), encode_position_report_a(a3),
          encode_base_station_report(bs), encode_static_voyage_data(sv),
          encode_class_b_position_report(b18), encode_extended_class_b_position_report(b19),
          encode_static_data_report_a(s24a), encode_static_data_report_b(s24b),
          encode_aid_to_navigation_report(aton)}) {
      for (const auto& s : enc.encode(b)) sentences += s;
    }
  }
};

std::vector<Json> json_lines(const std::string& out) {
  std::vector<Json> v;
  for (const auto& l : split_lines(out)) {
    if (!l.empty() && l[0] == '{') v.push_back(Json::parse(l));
  }
  return v;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '@')) s.pop_back();
  return s;
}

}  // namespace

TEST(AisDecoders, GpsdecodeDecodesEveryMessageType) {
  const Fixture f;
  const std::string path = write_temp_file("vw_ais_gpsdecode.aivdm", f.sentences);
  int rc = 0;
  // -s: report type 24 parts A and B separately.
  const auto d = json_lines(run_command("gpsdecode -s -j < " + path + " 2>&1", &rc));
  ASSERT_EQ(rc, 0);
  ASSERT_EQ(d.size(), 9u) << f.sentences;

  const Json& a1 = d[0];
  EXPECT_EQ(a1["type"], 1);
  EXPECT_EQ(a1["mmsi"], f.a1.mmsi);
  EXPECT_EQ(a1["status"], 0);
  // gpsd prints the turn in deg/min, (ROT_AIS / 4.733)^2 rounded: 15 -> 10.04 -> 10.
  EXPECT_NEAR(a1["turn"].get<double>(), 10.0, 0.5);
  EXPECT_NEAR(a1["speed"].get<double>(), 12.3, 1e-9);
  EXPECT_EQ(a1["accuracy"], true);
  EXPECT_NEAR(a1["lat"].get<double>(), f.a1.position->lat_deg, kPosTol);
  EXPECT_NEAR(a1["lon"].get<double>(), f.a1.position->lon_deg, kPosTol);
  EXPECT_NEAR(a1["course"].get<double>(), 123.5, 0.051);  // 123.45 -> 1234 or 1235 (binary)
  EXPECT_EQ(a1["heading"], 122);
  EXPECT_EQ(a1["second"], 17);
  EXPECT_EQ(a1["maneuver"], 1);
  EXPECT_EQ(a1["raim"], true);
  EXPECT_EQ(a1["radio"], sotdma_bits(f.a1.sotdma));

  const Json& a3 = d[1];
  EXPECT_EQ(a3["type"], 3);
  EXPECT_EQ(a3["repeat"], 1);
  EXPECT_EQ(a3["status"], 5);
  EXPECT_EQ(a3["turn"], "nan");
  EXPECT_EQ(a3["heading"], 511);
  EXPECT_EQ(a3["second"], 60);
  EXPECT_NEAR(a3["lat"].get<double>(), -33.8675, kPosTol);
  EXPECT_NEAR(a3["lon"].get<double>(), 151.2070, kPosTol);
  EXPECT_EQ(a3["radio"], itdma_bits(f.a3.itdma));

  const Json& bs = d[2];
  EXPECT_EQ(bs["type"], 4);
  EXPECT_EQ(bs["mmsi"], 2442000);
  EXPECT_EQ(bs["timestamp"], "2026-12-13T08:30:15Z");
  EXPECT_EQ(bs["epfd"], 7);
  EXPECT_NEAR(bs["lat"].get<double>(), 51.9, kPosTol);
  EXPECT_EQ(bs["radio"], sotdma_bits(f.bs.sotdma));

  const Json& sv = d[3];
  EXPECT_EQ(sv["type"], 5);
  EXPECT_EQ(sv["ais_version"], 2);
  EXPECT_EQ(sv["imo"], 9123456);
  EXPECT_EQ(sv["callsign"], "PD1234");
  EXPECT_EQ(sv["shipname"], "VIRTUAL WATERWAY");
  EXPECT_EQ(sv["shiptype"], 79);
  EXPECT_EQ(sv["to_bow"], 100);
  EXPECT_EQ(sv["to_stern"], 35);
  EXPECT_EQ(sv["to_port"], 6);
  EXPECT_EQ(sv["to_starboard"], 5);
  EXPECT_EQ(sv["epfd"], 1);
  EXPECT_EQ(sv["eta"], "12-24T18:30Z");
  EXPECT_NEAR(sv["draught"].get<double>(), 3.5, 1e-9);
  EXPECT_EQ(sv["destination"], "ROTTERDAM");
  EXPECT_EQ(sv["dte"], 0);

  const Json& b18 = d[4];
  EXPECT_EQ(b18["type"], 18);
  EXPECT_NEAR(b18["speed"].get<double>(), 5.6, 1e-9);
  EXPECT_NEAR(b18["lat"].get<double>(), 52.0001, kPosTol);
  EXPECT_NEAR(b18["lon"].get<double>(), 5.0002, kPosTol);
  EXPECT_NEAR(b18["course"].get<double>(), 270.1, 1e-9);
  EXPECT_EQ(b18["heading"], 271);
  EXPECT_EQ(b18["second"], 33);
  EXPECT_EQ(b18["cs"], true);
  EXPECT_EQ(b18["display"], true);
  EXPECT_EQ(b18["msg22"], true);
  EXPECT_EQ(b18["radio"], (1u << 19) | itdma_bits(kClassBCsCommState));

  const Json& b19 = d[5];
  EXPECT_EQ(b19["type"], 19);
  EXPECT_EQ(b19["shipname"], "SAILOR");
  EXPECT_EQ(b19["shiptype"], 37);
  EXPECT_EQ(b19["to_bow"], 8);
  EXPECT_NEAR(b19["speed"].get<double>(), 3.2, 1e-9);
  EXPECT_EQ(b19["heading"], 511);

  EXPECT_EQ(d[6]["type"], 24);
  EXPECT_EQ(d[6]["part"], "A");
  EXPECT_EQ(d[6]["shipname"], "SAILOR II");
  // After a part A of the same MMSI gpsd prints part B merged with it (no "part" key).
  EXPECT_EQ(d[7].value("part", std::string("B")), "B");
  EXPECT_EQ(d[7]["mmsi"], f.s24b.mmsi);
  EXPECT_EQ(d[7]["shiptype"], 37);
  EXPECT_EQ(d[7]["callsign"], "PB9999");
  EXPECT_EQ(d[7]["model"], 3);
  EXPECT_EQ(d[7]["serial"], 12345);
  EXPECT_EQ(d[7]["vendorid"].get<std::string>().substr(0, 3), "VWS");
  EXPECT_EQ(d[7]["to_bow"], 10);

  const Json& at = d[8];
  EXPECT_EQ(at["type"], 21);
  EXPECT_EQ(at["aid_type"], 20);
  EXPECT_EQ(at["name"], f.aton.name);
  EXPECT_NEAR(at["lat"].get<double>(), 51.95, kPosTol);
  EXPECT_EQ(at["virtual_aid"], true);
  EXPECT_EQ(at["second"], 20);
  EXPECT_EQ(at["epfd"], 7);
}

TEST(AisDecoders, LibaisDecodesEveryMessageType) {
  const Fixture f;
  const std::string path = write_temp_file("vw_ais_libais.aivdm", f.sentences);
  // Reassemble fragments, decode each payload with libais, print one JSON object per message.
  const std::string script =
      "import ais, json, sys\n"
      "parts = []\n"
      "for line in open(sys.argv[1]):\n"
      "    f = line.strip().split('*')[0].split(',')\n"
      "    parts.append(f[5])\n"
      "    if f[1] == f[2]:\n"
      "        print(json.dumps(ais.decode(''.join(parts), int(f[6])), default=str))\n"
      "        parts = []\n";
  const std::string spath = write_temp_file("vw_libais_decode.py", script);
  int rc = 0;
  const auto d = json_lines(run_command("/usr/bin/python3 " + spath + " " + path + " 2>&1", &rc));
  ASSERT_EQ(rc, 0);
  ASSERT_EQ(d.size(), 9u);

  const Json& a1 = d[0];
  EXPECT_EQ(a1["id"], 1);
  EXPECT_EQ(a1["mmsi"], f.a1.mmsi);
  EXPECT_NEAR(a1["rot"].get<double>(), 10.0, 0.1);  // (15 / 4.733)^2 = 10.04
  EXPECT_NEAR(a1["sog"].get<double>(), 12.3, 1e-5);
  EXPECT_NEAR(a1["y"].get<double>(), f.a1.position->lat_deg, 0.5 / 600000.0 + 1e-9);
  EXPECT_NEAR(a1["x"].get<double>(), f.a1.position->lon_deg, 0.5 / 600000.0 + 1e-9);
  EXPECT_NEAR(a1["cog"].get<double>(), 123.45, 0.051);
  EXPECT_EQ(a1["true_heading"], 122);
  EXPECT_EQ(a1["timestamp"], 17);
  EXPECT_EQ(a1["special_manoeuvre"], 1);
  EXPECT_EQ(a1["sync_state"], 0);
  EXPECT_EQ(a1["slot_timeout"], 1);
  EXPECT_EQ(a1["utc_hour"], 13);
  EXPECT_EQ(a1["utc_min"], 45);

  const Json& a3 = d[1];
  EXPECT_EQ(a3["id"], 3);
  EXPECT_EQ(a3["nav_status"], 5);
  EXPECT_EQ(a3["sync_state"], 2);
  EXPECT_EQ(a3["slot_increment"], 1000);
  EXPECT_EQ(a3["slots_to_allocate"], 2);
  EXPECT_EQ(a3["keep_flag"], true);
  EXPECT_EQ(a3["true_heading"], 511);

  const Json& bs = d[2];
  EXPECT_EQ(bs["id"], 4);
  EXPECT_EQ(bs["year"], 2026);
  EXPECT_EQ(bs["month"], 12);
  EXPECT_EQ(bs["day"], 13);
  EXPECT_EQ(bs["hour"], 8);
  EXPECT_EQ(bs["minute"], 30);
  EXPECT_EQ(bs["second"], 15);
  EXPECT_EQ(bs["fix_type"], 7);
  EXPECT_EQ(bs["slot_timeout"], 3);
  EXPECT_EQ(bs["received_stations"], 12);

  const Json& sv = d[3];
  EXPECT_EQ(sv["id"], 5);
  EXPECT_EQ(sv["imo_num"], 9123456);
  EXPECT_EQ(trimmed(sv["callsign"]), "PD1234");
  EXPECT_EQ(trimmed(sv["name"]), "VIRTUAL WATERWAY");
  EXPECT_EQ(trimmed(sv["destination"]), "ROTTERDAM");
  EXPECT_EQ(sv["type_and_cargo"], 79);
  EXPECT_EQ(sv["dim_a"], 100);
  EXPECT_EQ(sv["dim_d"], 5);
  EXPECT_EQ(sv["eta_month"], 12);
  EXPECT_EQ(sv["eta_day"], 24);
  EXPECT_EQ(sv["eta_hour"], 18);
  EXPECT_EQ(sv["eta_minute"], 30);
  EXPECT_NEAR(sv["draught"].get<double>(), 3.5, 1e-5);

  const Json& b18 = d[4];
  EXPECT_EQ(b18["id"], 18);
  EXPECT_NEAR(b18["sog"].get<double>(), 5.6, 1e-5);
  EXPECT_NEAR(b18["cog"].get<double>(), 270.1, 1e-4);
  EXPECT_EQ(b18["true_heading"], 271);
  EXPECT_EQ(b18["unit_flag"], 1);
  EXPECT_EQ(b18["display_flag"], 1);
  EXPECT_EQ(b18["commstate_flag"], 1);

  const Json& b19 = d[5];
  EXPECT_EQ(b19["id"], 19);
  EXPECT_EQ(trimmed(b19["name"]), "SAILOR");
  EXPECT_EQ(b19["type_and_cargo"], 37);

  EXPECT_EQ(d[6]["id"], 24);
  EXPECT_EQ(d[6]["part_num"], 0);
  EXPECT_EQ(trimmed(d[6]["name"]), "SAILOR II");
  EXPECT_EQ(d[7]["part_num"], 1);
  EXPECT_EQ(trimmed(d[7]["callsign"]), "PB9999");
  EXPECT_EQ(d[7]["type_and_cargo"], 37);
  EXPECT_EQ(d[7]["dim_a"], 10);

  const Json& at = d[8];
  EXPECT_EQ(at["id"], 21);
  EXPECT_EQ(at["aton_type"], 20);
  EXPECT_EQ(trimmed(at["name"]) + trimmed(at.value("name_ext", std::string())), f.aton.name);
  EXPECT_NEAR(at["y"].get<double>(), 51.95, 0.5 / 600000.0 + 1e-9);
  EXPECT_EQ(at["virtual_aton"], true);
}

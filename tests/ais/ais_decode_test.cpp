// Every message the AIS system emits, decoded by the real decoders — libais (python3-ais) and
// gpsd's gpsdecode — gives back the true values: position within half a 1/10000 minute, SOG,
// COG, heading, MMSI, names and static data; the own ship's reports come as !AIVDO.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "ais/ais_system.h"
#include "ais_test_util.h"

using namespace vw::ais;
using Json = nlohmann::json;

namespace {

constexpr double kStart = 1781078400.0;
constexpr double kPosTol_deg = 0.5 / 600000.0 + 1e-9;

struct Truth {
  double lat = 0, lon = 0, sog_kn = 0, cog_deg = 0, heading_deg = 0;
};

struct DecodeRun {
  std::string dir;
  std::map<std::pair<std::uint32_t, long>, Truth> truth;  // (mmsi, unix second) → state
  std::map<std::uint32_t, std::string> name_of;
  std::uint32_t own_mmsi = 0;
  Json metrics;
};

const DecodeRun& run_once() {
  static const DecodeRun run = [] {
    DecodeRun r;
    r.dir = test::temp_dir("decode");
    AisConfig config;
    config.by_vessel["pleasure"].transponder_class = TransponderClass::kBCs;
    config.by_vessel["sotdma_b"].transponder_class = TransponderClass::kBSo;
    config.by_vessel["extended_b"].transponder_class = TransponderClass::kBCs;
    config.by_vessel["extended_b"].extended_class_b = true;
    config.by_vessel["own"].mmsi = 211999001;
    config.by_vessel["own"].name = "OWN SHIP";
    config.by_vessel["own"].callsign = "DOWN1";
    config.by_vessel["own"].destination = "KOELN";
    ShoreStationConfig st;
    st.name = "vts";
    st.has_ais = true;
    st.base_station_mmsi = 2111009;
    st.position = test::demo_georeference().to_geo({2500.0, 8000.0});
    st.output.udp = false;
    st.output.log_file = "vts.log";
    config.stations.push_back(st);
    AidToNavigationConfig aid;
    aid.mmsi = 992111009;
    aid.name = "RHEIN KM 800 GREEN BUOY";
    aid.aid_type = 25;
    aid.position = {51.25, 6.69};
    config.aids.push_back(aid);
    config.own_ship = OwnShipConfig{"own", {}};
    config.own_ship->output.udp = false;
    config.own_ship->output.log_file = "own.log";
    AisSystem system(config, {"test.json", r.dir, 5, &test::demo_georeference()});

    test::FakeTraffic traffic;
    traffic.add("cargo_1", 2000, 7000, 10.0, 3.2);
    traffic.add("cargo_2", 2300, 9000, 190.0, 4.1, 0.4);
    traffic.add("fast", 1500, 8500, 355.0, 9.0);
    traffic.add("pleasure", 2600, 7600, 35.0, 5.5);
    traffic.add("sotdma_b", 2700, 7700, 270.0, 4.0);
    traffic.add("extended_b", 2800, 7800, 90.0, 3.0);
    traffic.add("own", 2400, 8100, 5.0, 3.5);
    for (double t = 0; t < 420.0; t += 1.0) {
      const auto view = traffic.view(t, kStart);
      system.on_step(view);
      for (const auto& v : view.vessels) {
        const auto g = test::demo_georeference().to_geo({v.state.x_m, v.state.y_m});
        Truth tr;
        tr.lat = g.lat_deg;
        tr.lon = g.lon_deg;
        tr.sog_kn =
            vw::core::mps_to_kn(std::hypot(v.state.ground_east_mps, v.state.ground_north_mps));
        // AIS angles are from true north: the grid's turned by the convergence (≈ 1.9° here).
        const double gamma_deg = vw::core::rad_to_deg(
            test::demo_georeference().true_north_grid_rad({v.state.x_m, v.state.y_m}));
        tr.cog_deg = vw::core::wrap_360(
            vw::core::rad_to_deg(std::atan2(v.state.ground_east_mps, v.state.ground_north_mps)) -
            gamma_deg);
        tr.heading_deg = vw::core::wrap_360(vw::core::rad_to_deg(v.state.heading_rad) - gamma_deg);
        r.truth[{system.mmsi_of(v.id), static_cast<long>(kStart + t)}] = tr;
        r.name_of[system.mmsi_of(v.id)] = v.id;
      }
      traffic.advance(1.0);
    }
    r.own_mmsi = system.mmsi_of("own");
    system.finish();
    r.metrics = system.metrics();
    return r;
  }();
  return run;
}

bool is_position_report(int id) { return id == 1 || id == 2 || id == 3 || id == 18 || id == 19; }

// The UTC second of a report's fix: the latest second at or before its reception whose
// second-of-minute is the report's time stamp.
long fix_second(const Json& m) {
  const long c = m["c"].get<long>();
  const int stamp = m["timestamp"].get<int>();
  return c - ((c % 60 - stamp) % 60 + 60) % 60;
}

double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 360.0)); }

}  // namespace

TEST(AisDecode, LibaisGivesTheTrueValues) {
  const DecodeRun& r = run_once();
  const auto messages = test::libais_decode(r.dir + "/vts.log");
  ASSERT_GT(messages.size(), 200u);
  std::set<int> types;
  int positions = 0;
  for (const auto& m : messages) {
    const int id = m["id"].get<int>();
    types.insert(id);
    const auto mmsi = m["mmsi"].get<std::uint32_t>();
    if (is_position_report(id)) {
      // The time stamp is the second of the fix; the report goes out within 5 s of it.
      const long fix = fix_second(m);
      EXPECT_LE(m["c"].get<long>() - fix, 5) << m.dump();
      const auto it = r.truth.find({mmsi, fix});
      ASSERT_NE(it, r.truth.end()) << m.dump();
      const Truth& t = it->second;
      EXPECT_NEAR(m["y"].get<double>(), t.lat, kPosTol_deg) << m.dump();
      EXPECT_NEAR(m["x"].get<double>(), t.lon, kPosTol_deg) << m.dump();
      EXPECT_NEAR(m["sog"].get<double>(), t.sog_kn, 0.05 + 1e-6) << m.dump();
      EXPECT_LE(angle_diff(m["cog"].get<double>(), t.cog_deg), 0.05 + 1e-4) << m.dump();
      EXPECT_LE(angle_diff(m["true_heading"].get<double>(), t.heading_deg), 0.5 + 1e-9) << m.dump();
      ++positions;
    } else if (id == 5) {
      const std::string& vessel = r.name_of.at(mmsi);
      if (vessel == "own") {
        EXPECT_EQ(test::trim_ais_text(m["name"].get<std::string>()), "OWN SHIP");
        EXPECT_EQ(test::trim_ais_text(m["callsign"].get<std::string>()), "DOWN1");
        EXPECT_EQ(test::trim_ais_text(m["destination"].get<std::string>()), "KOELN");
      } else {
        std::string expected = vessel;
        for (char& ch : expected) ch = ch == '_' ? '-' : static_cast<char>(std::toupper(ch));
        EXPECT_EQ(test::trim_ais_text(m["name"].get<std::string>()), expected.substr(0, 20));
      }
      EXPECT_EQ(m["type_and_cargo"].get<int>(), 79);
      EXPECT_EQ(m["dim_a"].get<int>() + m["dim_b"].get<int>(), 110);
      EXPECT_EQ(m["dim_c"].get<int>() + m["dim_d"].get<int>(), 12);  // 5.7 + 5.7 rounded each
      EXPECT_NEAR(m["draught"].get<double>(), 2.8, 0.05);
    } else if (id == 24) {
      if (m["part_num"].get<int>() == 0) {
        EXPECT_FALSE(test::trim_ais_text(m["name"].get<std::string>()).empty());
      } else {
        EXPECT_EQ(m["type_and_cargo"].get<int>(), 79);
      }
    } else if (id == 4) {
      EXPECT_EQ(mmsi, 2111009u);
      EXPECT_EQ(m["sentence"].get<std::string>(), "VDO");  // the station's own base station
      const auto g = test::demo_georeference().to_geo({2500.0, 8000.0});
      EXPECT_NEAR(m["y"].get<double>(), g.lat_deg, kPosTol_deg);
      EXPECT_NEAR(m["x"].get<double>(), g.lon_deg, kPosTol_deg);
      const long c = m["c"].get<long>();
      EXPECT_EQ(m["second"].get<int>(), c % 60);
      EXPECT_EQ(m["minute"].get<int>(), c / 60 % 60);
    } else if (id == 21) {
      EXPECT_EQ(mmsi, 992111009u);
      EXPECT_EQ(m["aton_type"].get<int>(), 25);
      EXPECT_NEAR(m["y"].get<double>(), 51.25, kPosTol_deg);
      EXPECT_NEAR(m["x"].get<double>(), 6.69, kPosTol_deg);
      std::string name = test::trim_ais_text(m["name"].get<std::string>());
      if (m.contains("name_ext")) name += test::trim_ais_text(m["name_ext"].get<std::string>());
      EXPECT_EQ(name, "RHEIN KM 800 GREEN BUOY");
    }
  }
  EXPECT_GT(positions, 200);
  for (int t : {1, 3, 4, 5, 18, 19, 21, 24}) EXPECT_TRUE(types.count(t)) << "no type " << t;
}

TEST(AisDecode, GpsdecodeGivesTheTrueValues) {
  const DecodeRun& r = run_once();
  const auto libais = test::libais_decode(r.dir + "/vts.log");
  const auto gpsd = test::gpsdecode(r.dir + "/vts.log");
  ASSERT_EQ(gpsd.size(), libais.size());  // every message decodes
  for (std::size_t i = 0; i < gpsd.size(); ++i) {
    const Json& g = gpsd[i];
    const Json& l = libais[i];
    ASSERT_EQ(g["type"].get<int>(), l["id"].get<int>());
    ASSERT_EQ(g["mmsi"].get<std::uint32_t>(), l["mmsi"].get<std::uint32_t>());
    if (!is_position_report(g["type"].get<int>())) {
      if (g["type"].get<int>() == 5) {
        EXPECT_EQ(test::trim_ais_text(g["shipname"].get<std::string>()),
                  test::trim_ais_text(l["name"].get<std::string>()));
      }
      continue;
    }
    EXPECT_EQ(g["second"].get<int>(), l["timestamp"].get<int>());
    const auto it = r.truth.find({g["mmsi"].get<std::uint32_t>(), fix_second(l)});
    ASSERT_NE(it, r.truth.end());
    EXPECT_NEAR(g["lat"].get<double>(), it->second.lat,
                kPosTol_deg + 1e-6);  // printed with 6 decimals
    EXPECT_NEAR(g["lon"].get<double>(), it->second.lon, kPosTol_deg + 1e-6);
    EXPECT_NEAR(g["speed"].get<double>(), it->second.sog_kn, 0.05 + 1e-6);
    EXPECT_LE(angle_diff(g["course"].get<double>(), it->second.cog_deg), 0.05 + 1e-4);
    EXPECT_LE(angle_diff(g["heading"].get<double>(), it->second.heading_deg), 0.5 + 1e-9);
  }
}

TEST(AisDecode, OwnShipGetsVdoForItselfAndVdmForOthers) {
  const DecodeRun& r = run_once();
  const auto messages = test::libais_decode(r.dir + "/own.log");
  int vdo = 0, vdm = 0;
  for (const auto& m : messages) {
    const bool own = m["mmsi"].get<std::uint32_t>() == r.own_mmsi;
    EXPECT_EQ(m["sentence"].get<std::string>(), own ? "VDO" : "VDM") << m.dump();
    (own ? vdo : vdm)++;
  }
  EXPECT_GE(vdo, 40);   // 420 s at 10 s, plus its type 5
  EXPECT_GT(vdm, 200);  // the others, the base station, the aid
  // And the shore station heard the own ship as any other.
  const auto at_vts = test::libais_decode(r.dir + "/vts.log");
  EXPECT_TRUE(std::any_of(at_vts.begin(), at_vts.end(), [&](const Json& m) {
    return m["mmsi"].get<std::uint32_t>() == r.own_mmsi;
  }));
}

TEST(AisDecode, SotdmaAndItdmaStatesAreConsistent) {
  const DecodeRun& r = run_once();
  const auto messages = test::libais_decode(r.dir + "/vts.log");
  int checked = 0;
  for (const auto& m : messages) {
    const int id = m["id"].get<int>();
    if (id == 3) {
      // ITDMA: the slot increment points at the next report of that station, one interval on.
      EXPECT_GT(m["slot_increment"].get<int>(), 0);
      EXPECT_LE(m["slot_increment"].get<int>(), 8191);
      ++checked;
    } else if (id == 1 && m.contains("slot_timeout")) {
      const int timeout = m["slot_timeout"].get<int>();
      EXPECT_GE(timeout, 0);
      EXPECT_LE(timeout, 7);
      if (timeout == 1) {
        const long c = m["c"].get<long>();
        EXPECT_EQ(m["utc_hour"].get<int>(), c / 3600 % 24);
        EXPECT_EQ(m["utc_min"].get<int>(), c / 60 % 60);
      }
      if (timeout == 2 || timeout == 4 || timeout == 6) {
        const long c = m["c"].get<long>();
        EXPECT_EQ(m["slot_number"].get<int>() / 375 * 10,
                  c % 60 / 10 * 10);  // slot in this second's range
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_EQ(r.metrics["receivers"]["vts"]["lost_collision"].get<int>(), 0);
}

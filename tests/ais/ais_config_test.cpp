// The "ais" and "shore_stations" sections: what they set, and bad input rejected with the JSON
// path of the culprit.
#include "ais/ais_config.h"

#include <gtest/gtest.h>

#include "ais/ais_static_data.h"
#include "ais/ais_system.h"
#include "ais_test_util.h"
#include "core/config_error.h"

using namespace vw::ais;
using Json = nlohmann::json;

namespace {

std::string error_path(const Json& ais, const Json& shore = nullptr) {
  try {
    parse_ais_config(ais, shore, "s.json", "/tmp");
  } catch (const vw::core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos);
    return e.json_path();
  }
  return "(accepted)";
}

}  // namespace

TEST(AisConfig, ParsesStationsOwnShipAndOverrides) {
  const Json ais = Json::parse(R"({
    "vessel_types": {"recreational": {"class": "B-CS"}, "tug": {"ship_type": 52}},
    "vessels": {"v1": {"mmsi": 211000001, "name": "ALPHA", "call_sign": "DA1", "draught_m": 3.1}},
    "own_ship": {"vessel": "v1", "output": {"udp": false}},
    "aids_to_navigation": [{"mmsi": 992110001, "name": "RED 1", "aid_type": 24,
                            "position": {"lat_deg": 51.25, "lon_deg": 6.7}}],
    "vdl": {"capture_ratio_db": null}
  })");
  const Json shore = Json::parse(R"({
    "s1": {"position": {"lat_deg": 51.2, "lon_deg": 6.7}, "antenna_height_m": 40,
           "ais": {"base_station_mmsi": 2110001, "output": {"udp": {"port": 12000, "tag_block": true}}},
           "radar": {"anything": "is the radar's business"}},
    "s2": {"position": {"lat_deg": 51.3, "lon_deg": 6.7}}
  })");
  const AisConfig c = parse_ais_config(ais, shore, "s.json", "/tmp");
  ASSERT_EQ(c.stations.size(), 1u);  // s2 has no AIS equipment
  EXPECT_EQ(c.stations[0].name, "s1");
  EXPECT_EQ(*c.stations[0].base_station_mmsi, 2110001u);
  EXPECT_EQ(c.stations[0].output.port, 12000);
  EXPECT_TRUE(c.stations[0].output.udp_tag_block);
  EXPECT_EQ(c.stations[0].output.log_file, "ais_s1.log");
  EXPECT_DOUBLE_EQ(c.stations[0].antenna_height_m, 40.0);
  ASSERT_TRUE(c.own_ship);
  EXPECT_FALSE(c.own_ship->output.udp);
  EXPECT_FALSE(c.vdl.capture_ratio_db.has_value());
  ASSERT_EQ(c.aids.size(), 1u);
  EXPECT_EQ(c.aids[0].aid_type, 24);

  vw::vessel::VesselType type = test::cargo_type();
  const AisStaticData d = static_data_for("v1", type, c);
  EXPECT_EQ(d.mmsi, 211000001u);
  EXPECT_EQ(d.name, "ALPHA");
  EXPECT_DOUBLE_EQ(d.draught_m, 3.1);
  EXPECT_EQ(d.transponder_class, TransponderClass::kA);
  type.name = "recreational";
  EXPECT_EQ(static_data_for("v2", type, c).transponder_class, TransponderClass::kBCs);
}

TEST(AisConfig, DefaultsAreDeterministicAndValid) {
  const auto type = test::cargo_type();
  const AisStaticData a = default_static_data("start_U_D_inland_motor_cargo.0", type);
  const AisStaticData b = default_static_data("start_U_D_inland_motor_cargo.0", type);
  EXPECT_EQ(a.mmsi, b.mmsi);
  EXPECT_TRUE(is_ship_mmsi(a.mmsi));
  EXPECT_NE(a.mmsi, default_static_data("start_U_D_inland_motor_cargo.1", type).mmsi);
  EXPECT_EQ(a.name, "START-U-D-INLAND-MOT");
  EXPECT_EQ(a.ship_type, 79);
  EXPECT_NEAR(a.dimensions.to_bow_m + a.dimensions.to_stern_m, type.length_m, 1e-9);
  EXPECT_NEAR(a.dimensions.to_port_m + a.dimensions.to_starboard_m, type.beam_m, 1e-9);
  EXPECT_EQ(a.callsign.size(), 6u);
}

TEST(AisConfig, BadInputNamesThePath) {
  EXPECT_EQ(error_path(Json::parse(R"({"vesels": {}})")), "/ais/vesels");
  EXPECT_EQ(error_path(Json::parse(R"({"vessels": {"v": {"mmsi": 12345}}})")),
            "/ais/vessels/v/mmsi");
  EXPECT_EQ(error_path(Json::parse(R"({"vessels": {"v": {"mmsi": 1211000001}}})")),
            "/ais/vessels/v/mmsi");
  EXPECT_EQ(error_path(Json::parse(R"({"vessels": {"v": {"name": "NAME WITH ~ TILDE"}}})")),
            "/ais/vessels/v/name");
  EXPECT_EQ(error_path(Json::parse(R"({"vessels": {"v": {"name": "A NAME LONGER THAN TWENTY"}}})")),
            "/ais/vessels/v/name");
  EXPECT_EQ(error_path(Json::parse(R"({"vessels": {"v": {"class": "C"}}})")),
            "/ais/vessels/v/class");
  EXPECT_EQ(error_path(Json::parse(R"({"vessels": {"v": {"draught_m": 30}}})")),
            "/ais/vessels/v/draught_m");
  EXPECT_EQ(error_path(Json::parse(
                R"({"vessels": {"a": {"mmsi": 211000001}, "b": {"mmsi": 211000001}}})")),
            "/ais/vessels/b/mmsi");
  EXPECT_EQ(error_path(Json::parse(R"({"vessel_types": {"tug": {"mmsi": 211000001}}})")),
            "/ais/vessel_types/tug/mmsi");
  EXPECT_EQ(error_path(Json::parse(R"({"own_ship": {}})")), "/ais/own_ship/vessel");
  EXPECT_EQ(
      error_path(Json::parse(
          R"({"aids_to_navigation": [{"mmsi": 211000001, "position": {"lat_deg": 0, "lon_deg": 0}}]})")),
      "/ais/aids_to_navigation/0/mmsi");
  EXPECT_EQ(
      error_path(Json::parse(
          R"({"aids_to_navigation": [{"mmsi": 992110001, "aid_type": 40, "position": {"lat_deg": 0, "lon_deg": 0}}]})")),
      "/ais/aids_to_navigation/0/aid_type");
  EXPECT_EQ(error_path(Json::parse(R"({"vdl": {"capture_ratio_db": -3}})")),
            "/ais/vdl/capture_ratio_db");
  EXPECT_EQ(error_path(Json::parse(R"({"chart_aids": {"world_file": "no/such.world.json"}})")),
            "/ais/chart_aids/world_file");
  EXPECT_EQ(
      error_path(nullptr, Json::parse(R"({"s": {"position": {"lat_deg": 95, "lon_deg": 0}}})")),
      "/shore_stations/s/position/lat_deg");
  EXPECT_EQ(
      error_path(
          nullptr,
          Json::parse(
              R"({"s": {"position": {"lat_deg": 51, "lon_deg": 6}, "antenna_height_m": -1}})")),
      "/shore_stations/s/antenna_height_m");
  EXPECT_EQ(
      error_path(
          nullptr,
          Json::parse(
              R"({"s": {"position": {"lat_deg": 51, "lon_deg": 6}, "ais": {"base_station_mmsi": 211000001}}})")),
      "/shore_stations/s/ais/base_station_mmsi");
  EXPECT_EQ(
      error_path(
          nullptr,
          Json::parse(
              R"({"s": {"position": {"lat_deg": 51, "lon_deg": 6}, "ais": {"output": {"udp": {"port": 70000}}}}})")),
      "/shore_stations/s/ais/output/udp/port");
  EXPECT_EQ(error_path(nullptr, Json::parse(R"({"s": {"postion": {}}})")),
            "/shore_stations/s/position");
  EXPECT_EQ(error_path(nullptr, Json::parse(R"([{"position": {"lat_deg": 51, "lon_deg": 6}}])")),
            "/shore_stations");
  EXPECT_EQ(error_path(nullptr, Json::array()), "(accepted)");  // an empty list: no stations
  EXPECT_EQ(
      error_path(
          nullptr,
          Json::parse(
              R"({"s": {"position": {"lat_deg": 51, "lon_deg": 6}, "ais": {"reciever": true}}})")),
      "/shore_stations/s/ais/reciever");
}

TEST(AisConfig, UnbindableDestinationIsAConfigError) {
  AisConfig c;
  ShoreStationConfig st;
  st.name = "s";
  st.has_ais = true;
  st.output.host = "no-such-host.invalid";
  st.output.log_file = "";
  c.stations.push_back(st);
  try {
    AisSystem system(c, {"s.json", test::temp_dir("bind"), 1, &test::demo_georeference()});
    FAIL() << "accepted an unresolvable host";
  } catch (const vw::core::ConfigError& e) {
    EXPECT_EQ(e.json_path(), "/shore_stations/s/ais/output/udp");
  }
  try {
    AisSystem system(AisConfig{}, {"s.json", test::temp_dir("nogeo"), 1, nullptr});
    FAIL() << "accepted a net without geo-reference";
  } catch (const vw::core::ConfigError& e) {
    EXPECT_EQ(e.json_path(), "/ais");
  }
}

TEST(AisConfig, OutputFilesAndOwnShipNamesAreChecked) {
  // An empty log file name would skip the log silently; ".." leaves the output folder; "/" and
  // "/dev/null" are no files (an absolute path of a file is allowed: given on purpose).
  for (const std::string bad : {"", "/", "/dev/null", "../ais.log", "logs/"}) {
    const Json ais = {
        {"own_ship", {{"vessel", "v1"}, {"output", {{"udp", false}, {"log_file", bad}}}}}};
    EXPECT_EQ(error_path(ais), "/ais/own_ship/output/log_file") << bad;
  }
  const Json shore = Json::parse(R"({"s1": {"position": {"lat_deg": 51.2, "lon_deg": 6.7},
    "ais": {"base_station_mmsi": 2110001, "output": {"udp": false, "log_file": ""}}}})");
  EXPECT_EQ(error_path(Json::object(), shore), "/shore_stations/s1/ais/output/log_file");
  EXPECT_EQ(error_path(Json{{"own_ship", {{"vessel", ""}}}}), "/ais/own_ship/vessel");
  const Json ok = {
      {"own_ship", {{"vessel", "v1"}, {"output", {{"udp", false}, {"log_file", "ais/own.log"}}}}}};
  EXPECT_EQ(error_path(ok), "(accepted)");
}

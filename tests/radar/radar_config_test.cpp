// Bad input gives a clear error naming the file and JSON path; a consumer that is not there
// never stalls the radar (drops are counted).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../temp_path.h"
#include "core/config_error.h"
#include "radar/radar_parameters.h"
#include "radar/radar_section.h"
#include "radar/radar_system.h"

using nlohmann::json;
using namespace vw::radar;
using vw::core::ConfigError;

namespace {

// The JSON path of the ConfigError `f` throws, or "" when it does not throw.
template <typename F>
std::string error_path(F f, std::string* message = nullptr) {
  try {
    f();
  } catch (const ConfigError& e) {
    if (message) *message = e.what();
    return e.json_path();
  }
  return "";
}

json site_with(const json& parameters) {
  return json{
      {"sites",
       json::array({json{
           {"id", "a"}, {"x_m", 0}, {"y_m", 0}, {"udp", false}, {"parameters", parameters}}})}};
}

}  // namespace

TEST(RadarConfig, DerivedValues) {
  RadarParameters p;
  p.pulse_length_s = 100e-9;
  EXPECT_NEAR(p.range_resolution_m(), 14.99, 0.01);  // c·τ/2
  EXPECT_NEAR(p.wavelength_m(), 0.03186, 1e-5);
  p.antenna_length_m = 3.0;
  EXPECT_NEAR(p.horizontal_beam_rad(), 1.2 * 0.03186 / 3.0, 1e-5);
  EXPECT_NEAR(p.cell_size_m() * p.range_cells, p.max_range_m, 0.01);
}

TEST(RadarConfig, ImpossibleParametersNameTheirPath) {
  auto parse = [](const json& j) {
    return [j] { read_radar_section(site_with(j), "s.json", ".", nullptr); };
  };
  std::string message;
  EXPECT_EQ(error_path(parse({{"antenna_length_m", 0}}), &message),
            "/radar/sites/0/parameters/antenna_length_m");
  EXPECT_NE(message.find("s.json"), std::string::npos) << message;
  EXPECT_EQ(error_path(parse({{"antenna_length_m", 0.05}})),
            "/radar/sites/0/parameters/antenna_length_m");  // Θ > 10°
  EXPECT_EQ(error_path(parse({{"range_cells", 100000}})), "/radar/sites/0/parameters/range_cells");
  EXPECT_EQ(error_path(parse({{"range_cells", 16}, {"max_range_m", 48000}})),
            "/radar/sites/0/parameters/range_cells");  // 3 km cells
  EXPECT_EQ(error_path(parse({{"range_cells", 65536}, {"azimuths", 4096}})),
            "/radar/sites/0/parameters/range_cells");  // 2^28 cells
  EXPECT_EQ(error_path(parse({{"pulse_length_ns", 20}})),
            "/radar/sites/0/parameters/pulse_length_ns");
  EXPECT_EQ(error_path(parse({{"rotation_period_s", 0.5}})),
            "/radar/sites/0/parameters/rotation_period_s");
  EXPECT_EQ(error_path(parse({{"video_bits", 3}})), "/radar/sites/0/parameters/video_bits");
  EXPECT_EQ(error_path(parse({{"azimuths", 4000}})), "/radar/sites/0/parameters/azimuths");
  EXPECT_EQ(error_path(parse({{"band", "K"}})), "/radar/sites/0/parameters/band");
  EXPECT_EQ(error_path(parse({{"beam_width", 1}})),
            "/radar/sites/0/parameters/beam_width");  // unknown key
  EXPECT_EQ(error_path(parse({{"pulse_length_ns", 800}})), "");
}

TEST(RadarConfig, SectionErrors) {
  auto parse = [](const std::string& text) {
    return [text] { read_radar_section(json::parse(text), "s.json", ".", nullptr); };
  };
  EXPECT_EQ(error_path(parse(R"({})")), "/radar");
  EXPECT_EQ(error_path(parse(R"({"sites": [{"id": "a"}]})")), "/radar/sites/0/x_m");
  EXPECT_EQ(error_path(parse(R"({"sites": [{"id": "a", "lat_deg": 39, "lon_deg": -76}]})")),
            "/radar/sites/0/lat_deg");  // no projection
  EXPECT_EQ(error_path(parse(R"({"sites": [{"x_m": 0, "y_m": 0}]})")), "/radar/sites/0/id");
  EXPECT_EQ(error_path(parse(R"({"vessels": [{"sic": 3}]})")), "/radar/vessels/0/vessel_id");
  EXPECT_EQ(error_path(parse(R"({"world": "nowhere.world.json", "sites": []})")), "/radar/world");
  EXPECT_EQ(
      error_path(parse(R"({"effects": {"sea_state": 9}, "vessels": [{"vessel_type": "tug"}]})")),
      "/radar/effects/sea_state");
  EXPECT_EQ(
      error_path(parse(
          R"({"effects": {"rain_cells": [{"x_m": 0, "y_m": 0, "radius_m": 100}]}, "vessels": [{"vessel_type": "tug"}]})")),
      "/radar/effects/rain_cells/0/rate_mm_h");
  EXPECT_EQ(
      error_path(parse(R"({"sites": [{"id": "a", "x_m": 0, "y_m": 0, "udp": {"port": 70000}}]})")),
      "/radar/sites/0/udp/port");
  EXPECT_EQ(error_path(parse(R"({"vessels": [{"vessel_type": "tug", "colour": 1}]})")),
            "/radar/vessels/0/colour");
}

TEST(RadarConfig, SiteOnLandBelowTheTerrainAndUnreachableDestination) {
  const auto dir = vw::test::process_temp_path("radar_config_test");
  std::filesystem::create_directories(dir);
  const std::string world_file = (dir / "island.world.json").string();
  {  // a square island of enc2sumo's world format
    json w{{"type", "FeatureCollection"},
           {"vw_world", {{"format", "vw-world-geojson"}, {"version", 1}}},
           {"features",
            json::array({json{
                {"type", "Feature"},
                {"properties", {{"layer", "land"}, {"class", "LNDARE"}}},
                {"geometry",
                 {{"type", "Polygon"},
                  {"coordinates",
                   json::array({json::array({json::array({-500, -500}), json::array({500, -500}),
                                             json::array({500, 500}), json::array({-500, 500}),
                                             json::array({-500, -500})})})}}}}})}};
    std::ofstream(world_file) << w.dump();
  }
  auto build = [&](double height, const std::string& host) {
    return [=] {
      json section{{"world", world_file},
                   {"land_height_m", 20},
                   {"sites", json::array({json{{"id", "hill"},
                                               {"x_m", 0},
                                               {"y_m", 0},
                                               {"parameters", {{"antenna_height_m", height}}},
                                               {"udp", {{"host", host}, {"port", 8600}}}}})}};
      RadarSystemSetup setup;
      setup.out_dir = dir.string();
      build_radar_system(section, "s.json", dir.string(), setup);
    };
  };
  std::string message;
  EXPECT_EQ(error_path(build(12, "127.0.0.1"), &message),
            "/radar/sites/0/parameters/antenna_height_m");
  EXPECT_NE(message.find("on land"), std::string::npos) << message;
  EXPECT_EQ(error_path(build(35, "127.0.0.1")), "");
  EXPECT_EQ(error_path(build(35, "no-such-host.invalid")), "/radar/sites/0/udp");
  std::filesystem::remove_all(dir);
}

TEST(RadarConfig, NobodyListeningNeverStallsAndDropsAreCounted) {
  // A port on loopback nobody listens on: sends are refused (ICMP), counted, and the run goes on.
  json section{{"sites", json::array({json{
                             {"id", "a"},
                             {"x_m", 0},
                             {"y_m", 0},
                             {"udp", {{"host", "127.0.0.1"}, {"port", 9}}},
                             {"parameters", {{"range_cells", 256}, {"rotation_period_s", 1}}}}})}};
  RadarSystem system(read_radar_section(section, "s.json", ".", nullptr), RadarSystemSetup{});
  for (int k = 0; k <= 3; ++k) {
    vw::vessel::TrafficView view;
    view.t_s = k;
    system.on_step(view);
  }
  const json m = system.metrics().at("radars").at("a");
  EXPECT_EQ(m.at("spokes").get<int>(), 3 * 4096);
  EXPECT_GT(m.at("udp_dropped").get<int>(), 0);
  EXPECT_EQ(m.at("udp_sent").get<int>() + m.at("udp_dropped").get<int>(),
            m.at("datagrams").get<int>());
}

TEST(RadarConfig, IdsAndPcapFilesAreUniqueAndStayInsideTheOutputFolder) {
  const auto section = [](const json& sites) { return json{{"sites", sites}}; };
  const json a = {{"id", "a"}, {"x_m", 0}, {"y_m", 0}, {"udp", false}};
  const json b = {{"id", "b"}, {"x_m", 100}, {"y_m", 0}, {"udp", false}};
  std::string message;
  EXPECT_EQ(error_path(
                [&] {
                  read_radar_section(section(json::array({a, a})), "s.json", ".", nullptr);
                },
                &message),
            "/radar/sites/1/id");
  EXPECT_NE(message.find("/radar/sites/0"), std::string::npos) << message;  // names the other one
  json a_pcap = a, b_pcap = b;
  a_pcap["pcap"] = "radar.pcap";
  b_pcap["pcap"] = "radar.pcap";
  EXPECT_EQ(error_path([&] {
              read_radar_section(section(json::array({a_pcap, b_pcap})), "s.json", ".", nullptr);
            }),
            "/radar/sites/1/pcap");
  // An absolute file is the user's explicit choice (docs/scenario.md); a folder, a device and a
  // way out of the output folder are not.
  for (const std::string bad : {"", "/", "/dev/null", "../radar.pcap"}) {
    json c = a;
    c["pcap"] = bad;
    EXPECT_EQ(
        error_path([&] { read_radar_section(section(json::array({c})), "s.json", ".", nullptr); },
                   &message),
        "/radar/sites/0/pcap")
        << bad;
    EXPECT_NE(message.find("s.json"), std::string::npos);
  }
  EXPECT_EQ(error_path([&] {
              read_radar_section(section(json::array({a_pcap, b})), "s.json", ".", nullptr);
            }),
            "");
}

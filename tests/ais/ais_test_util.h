#pragma once
// Helpers of the AIS tests: a small fake traffic (vessels placed by hand on the demo waterway's
// geo-reference), temp directories, running the real decoders.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../protocols/ais_nmea_test_util.h"
#include "core/angles.h"
#include "core/geodesy.h"
#include "vessel/traffic_view.h"

namespace vw::ais::test {

inline std::string demo_net() { return std::string(VW_SOURCE_DIR) + "/sumo_net/demo/demo.net.xml"; }

inline const core::NetGeoreference& demo_georeference() {
  static const core::NetGeoreference geo(core::read_net_location(demo_net()));
  return geo;
}

inline vessel::VesselType cargo_type() {
  vessel::VesselType t;
  t.name = "inland_motor_cargo";
  t.length_m = 110.0;
  t.beam_m = 11.4;
  t.draft_m = 2.8;
  t.air_draft_m = 8.0;
  return t;
}

// Vessels with fixed states; view() builds the TrafficView of one step.
struct FakeTraffic {
  vessel::VesselType type = cargo_type();
  std::vector<std::string> ids;
  std::vector<vessel::VesselState> states;

  void add(const std::string& id, double x_m, double y_m, double heading_deg, double speed_mps,
           double rot_degps = 0.0) {
    vessel::VesselState s;
    s.x_m = x_m;
    s.y_m = y_m;
    s.heading_rad = heading_deg * 3.14159265358979323846 / 180.0;
    s.speed_mps = speed_mps;
    s.rot_radps = rot_degps * 3.14159265358979323846 / 180.0;
    s.ground_east_mps = speed_mps * std::sin(s.heading_rad);
    s.ground_north_mps = speed_mps * std::cos(s.heading_rad);
    ids.push_back(id);
    states.push_back(s);
  }
  // Moves every vessel along its ground velocity for dt.
  void advance(double dt_s) {
    for (auto& s : states) {
      s.heading_rad += s.rot_radps * dt_s;
      s.x_m += s.ground_east_mps * dt_s;
      s.y_m += s.ground_north_mps * dt_s;
    }
  }
  vessel::TrafficView view(double t_s, double start_utc_s = 1781078400.0) const {
    vessel::TrafficView v;
    v.t_s = t_s;
    v.step_s = 1.0;
    v.utc_s = start_utc_s + t_s;
    v.georeference = &demo_georeference();
    for (std::size_t i = 0; i < ids.size(); ++i) v.vessels.push_back({ids[i], type, states[i]});
    return v;
  }
};

// One folder per test process: CTest runs the tests of one executable as parallel processes.
inline std::string temp_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/ais_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string slurp(const std::string& path) { return protocols::test::read_file(path); }

inline std::string run(const std::string& command, int* status = nullptr) {
  return protocols::test::run_command(command, status);
}

// libais (python3-ais) decodes a log/stream file: one JSON object per message, with "c" (the
// tag block time, when present) — see ais_libais_decode.py.
inline std::vector<nlohmann::json> libais_decode(const std::string& file) {
  int status = 0;
  const std::string out = run(
      "/usr/bin/python3 " + std::string(VW_SOURCE_DIR) + "/tests/ais/ais_libais_decode.py " + file,
      &status);
  EXPECT_EQ(status, 0) << out;
  std::vector<nlohmann::json> messages;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) messages.push_back(nlohmann::json::parse(line));
  }
  return messages;
}

// gpsdecode (gpsd-clients) on the sentences of a file with the tag blocks removed (-s: type 24
// parts separately).
inline std::vector<nlohmann::json> gpsdecode(const std::string& file) {
  int status = 0;
  const std::string out = run("sed 's/^\\\\[^\\\\]*\\\\//' " + file + " | gpsdecode -s", &status);
  EXPECT_EQ(status, 0);
  std::vector<nlohmann::json> messages;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '{') messages.push_back(nlohmann::json::parse(line));
  }
  return messages;
}

inline std::string trim_ais_text(std::string s) {
  while (!s.empty() && (s.back() == '@' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace vw::ais::test

#pragma once
// The AIS benchmark's fleet and run, shared by vw_ais_bench and the combined figure of
// vw_sensors_bench: n vessels in a 60 km × 60 km coastal area (a fifth class B, a tenth
// moored, some turning), two VTS masts and an own ship, 1 s steps; CPU is the thread's.
#include <time.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ais/ais_system.h"
#include "core/angles.h"
#include "core/geodesy.h"
#include "core/random_stream.h"

namespace vw::bench {

struct AisBenchResult {
  double cpu_s = 0.0;  // thread CPU time of on_step + finish
  nlohmann::json metrics;
};

inline double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

inline AisBenchResult run_ais_bench(int n, double duration_s) {
  const core::NetGeoreference geo(
      core::read_net_location(std::string(VW_SOURCE_DIR) + "/sumo_net/demo/demo.net.xml"));
  const std::string out = (std::filesystem::temp_directory_path() / "vw_ais_bench").string();
  std::filesystem::create_directories(out);

  // A busy coastal area, 60 km × 60 km: two VTS masts, an own ship; a fifth of the fleet class B.
  ais::AisConfig config;
  for (int k = 0; k < 2; ++k) {
    ais::ShoreStationConfig st;
    st.name = k == 0 ? "west" : "east";
    st.has_ais = true;
    st.antenna_height_m = 50.0;
    st.base_station_mmsi = 2110001 + k;
    st.position = geo.to_geo({-15000.0 + 30000.0 * k, 0.0});
    st.output.port = 10110;  // nobody listens: every datagram is sent and counted as refused
    st.output.log_file = st.name + ".log";
    config.stations.push_back(st);
  }
  config.own_ship = ais::OwnShipConfig{"v0", {}};
  config.own_ship->output.port = 10112;
  config.own_ship->output.log_file = "own.log";

  vessel::VesselType cargo;
  cargo.name = "inland_motor_cargo";
  cargo.length_m = 110;
  cargo.beam_m = 11.4;
  cargo.draft_m = 2.8;
  cargo.air_draft_m = 10;
  vessel::VesselType pleasure = cargo;
  pleasure.name = "recreational";
  pleasure.length_m = 12;
  pleasure.air_draft_m = 4;

  core::RandomStream rng(1, "ais_bench");
  std::vector<std::string> ids;
  std::vector<vessel::VesselState> states;
  for (int i = 0; i < n; ++i) {
    vessel::VesselState s;
    s.x_m = rng.uniform(-30000, 30000);
    s.y_m = rng.uniform(-30000, 30000);
    s.heading_rad = rng.uniform(0, 2 * core::kPi);
    s.speed_mps = i % 10 == 0 ? 0.0 : rng.uniform(1.0, 10.0);  // a tenth moored
    s.rot_radps = i % 7 == 0 ? core::deg_to_rad(0.4) : 0.0;    // some turning
    ids.push_back("v" + std::to_string(i));
    states.push_back(s);
  }
  ais::AisSystem system(config, {"bench", out, 1, &geo});

  double cpu_s = 0.0;
  for (double t = 0; t < duration_s; t += 1.0) {
    vessel::TrafficView view;
    view.t_s = t;
    view.step_s = 1.0;
    view.utc_s = 1781078400.0 + t;
    view.georeference = &geo;
    view.vessels.reserve(ids.size());
    for (int i = 0; i < n; ++i) {
      auto& s = states[i];
      s.heading_rad = core::wrap_two_pi(s.heading_rad + s.rot_radps);
      s.ground_east_mps = s.speed_mps * std::sin(s.heading_rad);
      s.ground_north_mps = s.speed_mps * std::cos(s.heading_rad);
      s.x_m += s.ground_east_mps;
      s.y_m += s.ground_north_mps;
      view.vessels.push_back({ids[i], i % 5 == 0 ? pleasure : cargo, s});
    }
    const double c0 = thread_cpu_s();
    system.on_step(view);
    cpu_s += thread_cpu_s() - c0;
  }
  const double c0 = thread_cpu_s();
  system.finish();
  cpu_s += thread_cpu_s() - c0;

  return {cpu_s, system.metrics()};
}

}  // namespace vw::bench

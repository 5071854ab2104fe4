// Cost of the navigation sensors and their NMEA encoding for 5,000 vessels at the sensors'
// default (real) rates, as % of one core: CPU time per simulated second × 100. Prints one line
// per equipment set; the sentences go to no sink (encoding only). Time is the thread's CPU
// time, so other load on a shared machine inflates the figure little. Then the same nine
// sensors all at 1 Hz, the AIS benchmark's run (vw_ais_bench, 300 s) in this process, and the
// headline: sensors (all nine, default rates) + NMEA + AIS.
//   build-X/bin/vw_sensors_bench [vessels] [simulated seconds] [log file: write every sentence]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ais_bench_run.h"
#include "core/geodesy.h"
#include "sensors/navigation_observer.h"

namespace {

struct Fleet {
  vw::vessel::VesselType type;
  std::vector<std::string> ids;
  std::vector<vw::vessel::VesselState> states;
};

Fleet make_fleet(int n) {
  Fleet f;
  f.type.name = "bench_ship";
  f.type.length_m = 110.0;
  f.type.beam_m = 11.4;
  f.type.draft_m = 2.8;
  for (int i = 0; i < n; ++i) {
    char id[32];
    std::snprintf(id, sizeof id, "ship_%05d", i);
    f.ids.push_back(id);
    vw::vessel::VesselState s;
    // A 5 km × 16 km box like the demo waterway: vessels 80 m apart on a grid.
    s.x_m = 80.0 * (i % 60);
    s.y_m = 80.0 * (i / 60);
    s.heading_rad = 0.3 * (i % 7);
    s.speed_mps = 4.0;
    s.ground_east_mps = 4.0 * std::sin(s.heading_rad);
    s.ground_north_mps = 4.0 * std::cos(s.heading_rad);
    s.rot_radps = 0.001 * ((i % 5) - 2);
    s.rudder_rad = 0.02;
    f.states.push_back(s);
  }
  return f;
}

double run(const nlohmann::json& equipment, int vessels, int seconds,
           const vw::core::NetGeoreference& geo, std::uint64_t* sentences,
           const std::string& log_file = "") {
  nlohmann::json outputs = nlohmann::json::array();
  if (!log_file.empty())
    outputs.push_back({{"type", "log"}, {"file", log_file}, {"timestamps", true}});
  nlohmann::json section = {
      {"outputs", outputs},
      {"depth", {{"constant_m", 6.0}}},
      {"world_segments", {{0.0, 2000.0, 5000.0, 2000.0}, {2500.0, 0.0, 2500.0, 6000.0}}},
      {"vessel_types", {{"bench_ship", equipment}}}};
  auto observer = vw::sensors::build_navigation_sensors(section, "bench.json", 1, &geo, "/tmp");
  Fleet f = make_fleet(vessels);
  vw::world::Environment env;
  double busy = 0.0;
  for (int t = 1; t <= seconds; ++t) {
    for (auto& s : f.states) {
      s.x_m += s.ground_east_mps;
      s.y_m += s.ground_north_mps;
      s.heading_rad += s.rot_radps;
    }
    vw::vessel::TrafficView view;
    view.t_s = t;
    view.utc_s = 1781078400.0 + t;
    view.georeference = &geo;
    view.environment = &env;
    for (int i = 0; i < vessels; ++i)
      view.vessels.push_back(
          {f.ids[static_cast<std::size_t>(i)], f.type, f.states[static_cast<std::size_t>(i)]});
    const double t0 = vw::bench::thread_cpu_s();
    observer->on_step(view);
    // The first step builds every vessel's equipment: not part of the steady cost.
    if (t > 1) busy += vw::bench::thread_cpu_s() - t0;
  }
  observer->finish();
  *sentences = observer->metrics()["sentences"].get<std::uint64_t>();
  return 100.0 * busy / (seconds - 1);
}

}  // namespace

int main(int argc, char** argv) {
  const int vessels = argc > 1 ? std::atoi(argv[1]) : 5000;
  const int seconds = argc > 2 ? std::atoi(argv[2]) : 21;
  const vw::core::NetGeoreference geo(
      vw::core::read_net_location(std::string(VW_SOURCE_DIR) + "/sumo_net/demo/demo.net.xml"));
  const std::vector<std::pair<const char*, nlohmann::json>> sets = {
      {"gps (1 Hz: GGA RMC VTG ZDA)", {{{"type", "gps"}, {"grade", "dgps"}}}},
      {"angular_gps (10 Hz: HDT THS)", {{{"type", "angular_gps"}}}},
      {"gyro_compass (10 Hz: HDT)", {{{"type", "gyro_compass"}}}},
      {"rate_gyro (5 Hz: ROT)", {{{"type", "rate_gyro"}}}},
      {"rudder_indicator (5 Hz: RSA)", {{{"type", "rudder_indicator"}}}},
      {"speed_log (1 Hz: VBW VHW)", {{{"type", "speed_log"}}}},
      {"depth_sounder (1 Hz: DBT DPT)", {{{"type", "depth_sounder"}}}},
      {"ultrasonic_distance (5 Hz, 5 rays)", {{{"type", "ultrasonic_distance"}, {"id", "us"}}}},
      {"laser_distance (10 Hz)", {{{"type", "laser_distance"}, {"id", "laser"}}}},
  };
  nlohmann::json all = nlohmann::json::array();
  for (const auto& [label, e] : sets) all.push_back(e[0]);
  if (argc > 3) {
    // Every sentence of the nine sensors to a log (byte-identity checks across encoder changes).
    // Failures on every sensor exercise the invalid and empty-field paths too.
    for (auto& e : all) {
      e["failures"] = {{{"mode", "total_failure"}, {"start_s", 5}, {"end_s", 8}},
                       {{"mode", "degraded"}, {"start_s", 8}, {"end_s", 11}, {"factor", 3}},
                       {{"mode", "step_offset"}, {"start_s", 11}, {"end_s", 14}, {"offset", 0.7}},
                       {{"mode", "frozen"}, {"start_s", 14}, {"end_s", 16}},
                       {{"mode", "dropout"}, {"start_s", 16}, {"end_s", 17}}};
    }
    std::uint64_t n = 0;
    run(all, vessels, seconds, geo, &n, argv[3]);
    std::printf("%llu sentences logged to %s\n", static_cast<unsigned long long>(n), argv[3]);
    return 0;
  }
  std::printf("navigation sensors + NMEA encoding, %d vessels, %d simulated s (no sink)\n", vessels,
              seconds - 1);
  std::uint64_t n = 0;
  for (const auto& [label, e] : sets) {
    const double pct = run(e, vessels, seconds, geo, &n);
    std::printf("  %-36s %7.2f %% of one core  %9.0f sentences/s\n", label, pct,
                static_cast<double>(n) / seconds);
  }
  const double pct = run(all, vessels, seconds, geo, &n);
  std::printf("  %-36s %7.2f %% of one core  %9.0f sentences/s\n", "ALL nine sensors per vessel",
              pct, static_cast<double>(n) / seconds);
  // The same equipment with every sensor at 1 Hz (a lighter, also common set-up).
  nlohmann::json all_1hz = all;
  for (auto& e : all_1hz) e["rate_hz"] = 1.0;
  std::uint64_t n_1hz = 0;
  const double pct_1hz = run(all_1hz, vessels, seconds, geo, &n_1hz);
  std::printf("  %-36s %7.2f %% of one core  %9.0f sentences/s\n", "ALL nine sensors, each at 1 Hz",
              pct_1hz, static_cast<double>(n_1hz) / seconds);
  // AIS: the run of vw_ais_bench (same fleet size, 300 simulated s), measured here.
  const double ais_s = 300.0;
  const vw::bench::AisBenchResult ais = vw::bench::run_ais_bench(vessels, ais_s);
  const double ais_pct = 100.0 * ais.cpu_s / ais_s;
  std::printf(
      "AIS (vw_ais_bench run in this process: %d vessels, %.0f s, 2 shore stations + own ship): "
      "%.2f %% of one core\n",
      vessels, ais_s, ais_pct);
  std::printf(
      "sensors + NMEA + AIS, %d vessels: %.2f %% of one core (all nine sensors at default rates "
      "%.2f + AIS %.2f)\n",
      vessels, pct + ais_pct, pct, ais_pct);
  std::printf("  with every sensor at 1 Hz: %.2f %% of one core (%.2f + AIS %.2f)\n",
              pct_1hz + ais_pct, pct_1hz, ais_pct);
  return 0;
}

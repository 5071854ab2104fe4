// AIS for 5,000 vessels in real time: the CPU the AIS system (transponders, slot selection,
// encoders, reception at two shore stations and an own ship, UDP and log output) takes per
// simulated second, as a percentage of one core. Prints figures; not a test.
//   vw_ais_bench [vessels] [simulated seconds]
#include <cstdio>
#include <cstdlib>

#include "ais_bench_run.h"

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 5000;
  const double duration_s = argc > 2 ? std::atof(argv[2]) : 600.0;
  const vw::bench::AisBenchResult result = vw::bench::run_ais_bench(n, duration_s);
  const double cpu_s = result.cpu_s;
  const auto& m = result.metrics;
  std::printf("AIS system, %d vessels, %.0f s simulated (1 s steps)\n", n, duration_s);
  std::printf("  transmitted %llu messages (%.0f per s), slot reuse %llu\n",
              static_cast<unsigned long long>(m["transmitted"].get<std::uint64_t>()),
              static_cast<double>(m["transmitted"].get<std::uint64_t>()) / duration_s,
              static_cast<unsigned long long>(m["slot_reuse"].get<std::uint64_t>()));
  for (const auto& [name, r] : m["receivers"].items()) {
    std::printf("  %-8s received %llu, lost to collisions %llu, out of range %llu\n", name.c_str(),
                static_cast<unsigned long long>(r["received"].get<std::uint64_t>()),
                static_cast<unsigned long long>(r["lost_collision"].get<std::uint64_t>()),
                static_cast<unsigned long long>(r["out_of_range"].get<std::uint64_t>()));
  }
  std::printf("  CPU %.3f s for %.0f s simulated: %.2f %% of one core in real time\n", cpu_s,
              duration_s, 100.0 * cpu_s / duration_s);
  return 0;
}

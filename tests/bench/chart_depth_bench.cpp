// Cost of the chart depth lookup (world::ChartDepth) on the Chesapeake cell: load time, and
// µs per query for points spread over the whole chart and for points on water only, as % of one
// core for 5,000 vessels queried once a second. Time is the thread's CPU time, so other load on
// a shared machine does not inflate the figure.
//   build-X/bin/vw_chart_depth_bench [world file] [queries]
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/random_stream.h"
#include "world/chart_depth.h"

namespace {

double cpu_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Best of five passes over the points, µs per query.
double us_per_query(const vw::world::ChartDepth& chart,
                    const std::vector<vw::core::NetPoint>& points) {
  double best_s = 1e300, sink = 0.0;
  for (int pass = 0; pass < 5; ++pass) {
    const double t0 = cpu_s();
    for (const auto& p : points) sink += chart.depth_m(p).value_or(0.0);
    best_s = std::min(best_s, cpu_s() - t0);
  }
  if (sink == 12345.678) std::puts("");  // keeps the loop
  return 1e6 * best_s / static_cast<double>(points.size());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file =
      argc > 1 && argv[1][0] ? argv[1]
                             : std::string(VW_SOURCE_DIR) + "/sumo_net/charts/US4MD81M.world.json";
  const int queries = argc > 2 ? std::atoi(argv[2]) : 200000;
  const double t0 = cpu_s();
  const vw::world::ChartDepth chart(file);
  const double load_s = cpu_s() - t0;

  // The Chesapeake chart's extent (network frame); other files: their own points fall outside
  // as often as they fall inside, which still times the strip walk.
  vw::core::RandomStream rng(7, "chart_depth_bench");
  std::vector<vw::core::NetPoint> anywhere, water;
  while (static_cast<int>(anywhere.size()) < queries) {
    const vw::core::NetPoint p{rng.uniform(-4280.0, 44726.0), rng.uniform(-3819.0, 69802.0)};
    anywhere.push_back(p);
    if (chart.depth_m(p)) water.push_back(p);
  }
  std::printf("%s: %zu depth areas, %zu land areas, load %.2f s CPU\n", file.c_str(),
              chart.depth_area_count(), chart.land_area_count(), load_s);
  for (const auto& [name, points] :
       {std::pair{"anywhere", &anywhere}, std::pair{"on water", &water}}) {
    const double us = us_per_query(chart, *points);
    std::printf("%-9s %7zu queries: %.3f us/query, 5,000 vessels at 1 Hz = %.3f %% of one core\n",
                name, points->size(), us, 5000.0 * us * 1e-6 * 100.0);
  }
  return 0;
}

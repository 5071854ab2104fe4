// Cost per vessel per step of the whole coupling (SUMO step, pilot + model, moveToXY) on the
// demo waterway with N vessels placed at t = 0. Prints one line per N.
// usage: vw_coupling_bench [N ...] (default: 100 1000 5000; above 1000 on a synthetic net)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/simulation_run.h"

namespace fs = std::filesystem;

namespace {

// First edges of the demo routes with their lengths (m), taken from demo.net.xml.
struct Start {
  const char* route;
  const char* edges;
  double length_m;
};

const Start kStarts[] = {
    {"U_D", "river_1_down river_2_down river_3_down", 5000.0},
    {"D_U", "river_3_up river_2_up river_1_up", 5900.0},
    {"C_D", "canal_1_in river_3_down", 3900.0},
    {"H_U", "harbour_1_out river_1_up", 950.0},
};

std::string write_routes(int n, const fs::path& dir) {
  const fs::path file = dir / ("bench_" + std::to_string(n) + ".rou.xml");
  std::ofstream out(file);
  out << "<routes>\n  <vType id=\"recreational\" vClass=\"ship\" length=\"12\" width=\"4\" "
         "minGap=\"1\" maxSpeed=\"6\"/>\n";
  double total = 0.0;
  for (const auto& s : kStarts) total += s.length_m - 50.0;
  for (const auto& s : kStarts)
    out << "  <route id=\"" << s.route << "\" edges=\"" << s.edges << "\"/>\n";
  // Spread the vessels evenly over the first edges, in order of departure position.
  std::vector<std::pair<double, std::string>> vehicles;
  const double spacing = total / n;
  int id = 0;
  for (const auto& s : kStarts) {
    for (double pos = 20.0; pos < s.length_m - 30.0 && id < n; pos += spacing) {
      vehicles.emplace_back(pos, std::string(s.route));
      out << "  <vehicle id=\"b" << id++ << "\" type=\"recreational\" route=\"" << s.route
          << "\" depart=\"0\" departPos=\"" << pos << "\" departSpeed=\"0\"/>\n";
    }
  }
  out << "</routes>\n";
  return file.string();
}

}  // namespace

// A synthetic waterway for thousands of vessels: `channels` parallel two-way channels of
// `length_m` with gentle bends, built by netconvert. Returns the net and a route file.
std::pair<std::string, std::string> synthetic_waterway(int n, const fs::path& dir) {
  const int channels = 20;
  const double length_m = 30000.0;
  const fs::path nod = dir / "synthetic.nod.xml", edg = dir / "synthetic.edg.xml";
  const fs::path net = dir / "synthetic.net.xml";
  std::ofstream nodes(nod), edges(edg);
  nodes << "<nodes>\n";
  edges << "<edges>\n";
  // Each channel is a chain of 2 km edges: SUMO's moveToXY searches the lanes near the route
  // position, and short edges keep that search short, as on real (chart) networks.
  const int segments = static_cast<int>(length_m / 2000.0);
  auto y_at = [](double x, double y0) { return y0 + 150.0 * std::sin(x / 2000.0); };
  for (int c = 0; c < channels; ++c) {
    const double y = 600.0 * c;
    for (int k = 0; k <= segments; ++k) {
      const double x = length_m * k / segments;
      nodes << "  <node id=\"n" << c << "_" << k << "\" x=\"" << x << "\" y=\"" << y_at(x, y)
            << "\" type=\"unregulated\"/>\n";
    }
    for (int k = 0; k < segments; ++k) {
      std::vector<std::string> points;
      for (double x = length_m * k / segments; x <= length_m * (k + 1) / segments + 1e-6;
           x += 100.0) {
        points.push_back(std::to_string(x) + "," + std::to_string(y_at(x, y)));
      }
      std::string shape, reverse;
      for (const auto& p : points) shape += p + " ";
      for (auto it = points.rbegin(); it != points.rend(); ++it) reverse += *it + " ";
      const std::string a = "n" + std::to_string(c) + "_" + std::to_string(k);
      const std::string b = "n" + std::to_string(c) + "_" + std::to_string(k + 1);
      edges << "  <edge id=\"c" << c << "_east_" << k << "\" from=\"" << a << "\" to=\"" << b
            << "\" numLanes=\"1\" width=\"60\" speed=\"6\" allow=\"ship\" spreadType=\"right\" "
               "shape=\""
            << shape << "\"/>\n"
            << "  <edge id=\"c" << c << "_west_" << k << "\" from=\"" << b << "\" to=\"" << a
            << "\" numLanes=\"1\" width=\"60\" speed=\"6\" allow=\"ship\" spreadType=\"right\" "
               "shape=\""
            << reverse << "\"/>\n";
    }
  }
  nodes << "</nodes>\n";
  edges << "</edges>\n";
  nodes.close();
  edges.close();
  const std::string command = "netconvert -n " + nod.string() + " -e " + edg.string() + " -o " +
                              net.string() + " --no-turnarounds true > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("netconvert failed: " + command);

  const fs::path routes = dir / ("synthetic_" + std::to_string(n) + ".rou.xml");
  std::ofstream out(routes);
  out << "<routes>\n  <vType id=\"recreational\" vClass=\"ship\" length=\"12\" width=\"4\" "
         "minGap=\"1\" maxSpeed=\"6\"/>\n";
  const int lanes = 2 * channels;
  const int per_lane = (n + lanes - 1) / lanes;
  const double spacing = (length_m - 200.0) / per_lane;
  std::vector<std::pair<double, std::string>> vehicles;
  for (int id = 0; id < n; ++id) {
    const int lane = id % lanes;
    const int c = lane / 2;
    const bool east = lane % 2 == 0;
    // Vessels start spread over the whole channel and sail to its end.
    const double from_start_m = 50.0 + spacing * (id / lanes);
    const int first = static_cast<int>(from_start_m / 2000.0);
    std::string route;
    for (int k = first; k < segments; ++k) {
      const int seg = east ? k : segments - 1 - k;
      route += "c" + std::to_string(c) + (east ? "_east_" : "_west_") + std::to_string(seg) + " ";
    }
    const double pos = from_start_m - 2000.0 * first;
    vehicles.emplace_back(from_start_m, "  <vehicle id=\"s" + std::to_string(id) +
                                            "\" type=\"recreational\" depart=\"0\" departPos=\"" +
                                            std::to_string(pos) +
                                            "\" departSpeed=\"0\"><route edges=\"" + route +
                                            "\"/></vehicle>\n");
  }
  for (const auto& [pos, text] : vehicles) out << text;
  out << "</routes>\n";
  return {net.string(), routes.string()};
}

int main(int argc, char** argv) {
  std::vector<int> counts;
  for (int i = 1; i < argc; ++i) counts.push_back(std::atoi(argv[i]));
  if (counts.empty()) counts = {100, 1000, 5000};
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  const fs::path dir = fs::temp_directory_path() / "vw_coupling_bench";
  fs::create_directories(dir);
  std::printf("%8s %8s %10s | %12s %12s %12s %12s | %12s %10s %8s %10s\n", "vessels", "steps",
              "wall_s", "sumo_us", "pilot+model", "moveToXY_us", "output_us", "work_us", "loop_us",
              "ours_%", "x_realtime");
  for (int n : counts) {
    vw::scenario::Scenario s = vw::scenario::default_scenario();
    s.sumo.config_file.clear();
    if (n <= 1000) {
      s.sumo.net_file = std::string(VW_SOURCE_DIR) + "/sumo_net/demo/demo.net.xml";
      s.sumo.route_files = {write_routes(n, dir)};
      s.duration_s = 300.0;
    } else {
      const auto [net, routes] = synthetic_waterway(n, dir);
      s.sumo.net_file = net;
      s.sumo.route_files = {routes};
      s.duration_s = 120.0;
    }
    vw::scenario::RunOptions options;
    options.out_dir = (dir / ("out_" + std::to_string(n))).string();
    options.quiet = true;
    const auto r = vw::scenario::run_scenario(s, options);
    const double vs = static_cast<double>(std::max(1L, r.timing.vessel_steps));
    const double us = 1e6 / vs;
    const double total =
        r.timing.sumo_step_s + r.timing.vessels_s + r.timing.move_s + r.timing.output_s;
    // "ours": pilot + model (what we add on top of SUMO's own step and moveToXY), as a share of
    // all the work of a step. The worker thread runs it beside SUMO's calls, so the step loop's
    // wall time ("loop_us") is less than the sum; real time is measured on the loop's wall time.
    std::printf("%8ld %8ld %10.2f | %12.2f %12.2f %12.2f %12.2f | %12.2f %10.2f %8.1f %10.1f\n",
                r.max_under_way, r.steps, r.wall_time_s, us * r.timing.sumo_step_s,
                us * r.timing.vessels_s, us * r.timing.move_s, us * r.timing.output_s, us * total,
                us * r.timing.loop_s, 100.0 * r.timing.vessels_s / total,
                r.sim_time_s / r.timing.loop_s);
  }
  return 0;
}

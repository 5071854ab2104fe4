// Cost per vessel per step of the whole coupling (SUMO step, pilot + model, moveToXY) on the
// demo waterway with N vessels placed at t = 0, side by side with plain `sumo` (its own
// kinematics) on the same net and demand with the same options. Prints one line per N.
// usage: vw_coupling_bench [--runs K] [--tolerance M] [--duration S] [--only every|tolerance]
// [--sumo-step P] [N ...] (default: 100 1000 5000; above 1000 on a synthetic net; P: vwsim's
// SUMO step, time.sumo_step_s, a whole multiple of the model's 1 s step, default 1; plain sumo
// always steps 1 s, the step of vwsim's outputs; S: simulated seconds, default
// 300 on the demo waterway and 120 on the synthetic net; a short S, or one hand-over only, saves
// the machine when profiling). With K runs, sumo and vwsim alternate K times; medians are
// printed, the ratio is the median of the pairs' ratios (pairing keeps it meaningful on a busy
// machine). Two hand-overs are run: every vessel at every step, and SUMO carrying vessels within M
// metres (default: vwsim's, RunOptions::hand_over_tolerance_m).
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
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

namespace {

struct PlainSumoRun {
  double wall_s = 0.0;      // the whole process: load and simulation
  double duration_s = 0.0;  // SUMO's own "Duration" (--duration-log.statistics): the simulation
};

// Plain `sumo` as its own process on the scenario's net and demand, with vwsim's SUMO options.
PlainSumoRun run_plain_sumo(const vw::scenario::Scenario& s) {
  std::string command = "sumo";
  for (const auto& a : vw::scenario::sumo_arguments(s, s.seed)) command += " '" + a + "'";
  command += " --end " + std::to_string(s.duration_s) + " --duration-log.statistics true 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start: " + command);
  PlainSumoRun run;
  std::array<char, 512> line{};
  while (std::fgets(line.data(), line.size(), pipe)) {
    const std::string text(line.data());
    // "Performance: Duration: 2.30s" (or "850ms"); the statistics later have another Duration.
    const auto at = text.find("Duration: ");
    if (at != std::string::npos && run.duration_s == 0.0) {
      char* end = nullptr;
      const double value = std::strtod(text.c_str() + at + 10, &end);
      run.duration_s = end && end[0] == 'm' ? value / 1000.0 : value;
    }
  }
  if (pclose(pipe) != 0) throw std::runtime_error("sumo failed: " + command);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

// Peak resident memory (MiB) of this process.
double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// Hand-over h (0: every vessel, every step; 1: the tolerance) under --only.
bool runs_hand_over(const std::string& only, int h) {
  return only.empty() || only == (h == 0 ? "every" : "tolerance");
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> counts;
  int runs = 1;
  double tolerance_m = vw::scenario::RunOptions().hand_over_tolerance_m;
  double duration_s = 0.0;   // 0: the defaults below
  std::string only;          // "": both hand-overs
  double sumo_step_s = 1.0;  // vwsim's SUMO step; the model and plain sumo step 1 s
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (std::string(argv[i]) == "--tolerance" && i + 1 < argc) {
      tolerance_m = std::atof(argv[++i]);
    } else if (std::string(argv[i]) == "--duration" && i + 1 < argc) {
      duration_s = std::atof(argv[++i]);
    } else if (std::string(argv[i]) == "--sumo-step" && i + 1 < argc) {
      sumo_step_s = std::atof(argv[++i]);
      if (!(sumo_step_s >= 1.0) || sumo_step_s != std::floor(sumo_step_s)) {
        std::fprintf(stderr, "vw_coupling_bench: --sumo-step takes whole seconds >= 1, not %s\n",
                     argv[i]);
        return 2;
      }
    } else if (std::string(argv[i]) == "--only" && i + 1 < argc) {
      only = argv[++i];
      if (only != "every" && only != "tolerance") {
        std::fprintf(stderr, "vw_coupling_bench: --only takes every or tolerance, not %s\n",
                     only.c_str());
        return 2;
      }
    } else {
      counts.push_back(std::atoi(argv[i]));
    }
  }
  if (counts.empty()) counts = {100, 1000, 5000};
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  const fs::path dir = fs::temp_directory_path() / "vw_coupling_bench";
  fs::create_directories(dir);
  std::printf(
      "vwsim's SUMO step (time.sumo_step_s): %g s; the model's step and plain sumo's: 1 s\n",
      sumo_step_s);
  std::printf(
      "%8s %-9s %6s %6s | %8s %11s %8s %9s %9s %7s | %8s %8s %6s | %8s %8s %8s %6s | %7s %7s "
      "%7s\n",
      "vessels", "hand-over", "steps", "sumo_n", "sumo_us", "pilot+model", "move_us", "output_us",
      "handed_%", "lane_%", "work_us", "loop_us", "ours_%", "vwsim_s", "sumo_s", "sumo_sim",
      "ratio", "x_loop", "x_vwsim", "x_sumo");
  // Two hand-overs side by side: every vessel at every step (tolerance 0), and the default
  // (SUMO's own step carries a vessel while it stays within 1 m of the model).
  const double tolerances_m[] = {0.0, tolerance_m};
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
    if (duration_s > 0.0) s.duration_s = duration_s;
    const vw::scenario::Scenario plain_scenario = s;  // plain sumo: SUMO at the model's step
    s.sumo_step_multiple = static_cast<int>(sumo_step_s / s.step_length_s);
    struct Figures {
      std::vector<double> vwsim_wall, ratios, loop;
      vw::scenario::RunSummary last;
    };
    Figures figures[2];
    std::vector<double> sumo_wall, sumo_sim;
    for (int k = 0; k < runs; ++k) {
      const PlainSumoRun plain = run_plain_sumo(plain_scenario);
      sumo_wall.push_back(plain.wall_s);
      sumo_sim.push_back(plain.duration_s);
      for (int h = 0; h < 2; ++h) {
        if (!runs_hand_over(only, h)) continue;
        vw::scenario::RunOptions options;
        options.out_dir = (dir / ("out_" + std::to_string(n) + "_" + std::to_string(h))).string();
        options.quiet = true;
        options.hand_over_tolerance_m = tolerances_m[h];
        const auto r = vw::scenario::run_scenario(s, options);
        figures[h].vwsim_wall.push_back(r.wall_time_s);
        figures[h].ratios.push_back(r.wall_time_s / plain.wall_s);
        figures[h].loop.push_back(r.timing.loop_s);
        figures[h].last = r;
      }
    }
    for (int h = 0; h < 2; ++h) {
      if (!runs_hand_over(only, h)) continue;
      // The breakdown is the last run's; the walls and the ratio are medians over the runs.
      const auto& r = figures[h].last;
      const double vs = static_cast<double>(std::max(1L, r.timing.vessel_steps));
      const double us = 1e6 / vs;
      const double total =
          r.timing.sumo_step_s + r.timing.vessels_s + r.timing.move_s + r.timing.output_s;
      // "ours": pilot + model (what we add on top of SUMO's own step and the hand-over), as a
      // share of all the work of a step. The worker thread runs it beside SUMO's calls, so the
      // step loop's wall time ("loop_us") is less than the sum. "ratio": vwsim's whole run
      // (SUMO's load included) over plain sumo's whole process; x_loop: real time over the step
      // loop alone. "sumo_n": SUMO's own steps (fewer than the model's "steps" with
      // --sumo-step). "handed_%": vessel-steps handed to SUMO; "lane_%": of them
      // onto the lane the model names (moveTo, no route search; the rest by moveToXY).
      const double sim_s = r.sim_time_s;
      const double loop_s = median(figures[h].loop);
      std::printf(
          "%8ld %-9s %6ld %6ld | %8.2f %11.2f %8.2f %9.2f %9.1f %7.1f | %8.2f %8.2f %6.1f | %8.2f "
          "%8.2f %8.2f %6.2f | %7.1f %7.1f %7.1f\n",
          r.max_under_way, h == 0 ? "every" : "tolerance", r.steps, r.timing.sumo_steps,
          us * r.timing.sumo_step_s, us * r.timing.vessels_s, us * r.timing.move_s,
          us * r.timing.output_s, 100.0 * static_cast<double>(r.timing.hand_overs) / vs,
          100.0 * static_cast<double>(r.timing.hand_overs_along_lane) / vs, us * total, us * loop_s,
          100.0 * r.timing.vessels_s / total, median(figures[h].vwsim_wall), median(sumo_wall),
          median(sumo_sim), median(figures[h].ratios), sim_s / loop_s,
          sim_s / median(figures[h].vwsim_wall), sim_s / median(sumo_wall));
      // The two parts of pilot+model: the serial traffic decisions (main thread, or the worker
      // when it decided them ahead) and the pilots and models (the worker, beside the hand-over).
      std::printf(
          "%8ld %-9s of pilot+model: traffic %.2f us (%ld of %ld steps decided ahead on the "
          "worker), pilots and models %.2f us\n",
          r.max_under_way, h == 0 ? "every" : "tolerance", us * r.timing.traffic_s,
          r.timing.traffic_steps_ahead, r.steps, us * (r.timing.vessels_s - r.timing.traffic_s));
    }
    // In-process: the peak covers SUMO (libsumo) and vwsim together, and the runs of the smaller
    // counts before: run one count alone for its own figure. (Plain sumo's peak is not taken
    // from the children's rusage: the forked child counts this process's memory before exec.)
    const double vwsim_mib = peak_mib();
    std::printf("%8d peak memory: vwsim (SUMO in-process) %.0f MiB = %.1f kB per vessel\n", n,
                vwsim_mib, 1024.0 * vwsim_mib / n);
    std::fflush(stdout);
  }
  return 0;
}

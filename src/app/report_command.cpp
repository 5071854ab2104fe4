#include "app/report_command.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/strict_number.h"
#include "io/plot_figure.h"

namespace vw::app {
namespace {

namespace fs = std::filesystem;
using io::PlotFigure;
using io::PlotSeries;

// One CSV record (RFC 4180 quoting; our files never break a record over lines).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};

Table read_csv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  Table t;
  std::string line;
  if (std::getline(in, line)) t.header = csv_fields(line);
  while (std::getline(in, line)) {
    if (!line.empty()) t.rows.push_back(csv_fields(line));
  }
  return t;
}

bool as_number(const std::string& s, double& v) {
  const auto number = core::parse_strict_number(s);
  if (number) v = *number;
  return number.has_value();
}

std::string file_name(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

// Counts of values in equal bins, for a distribution plot.
PlotSeries histogram(const std::vector<double>& values, const std::string& title) {
  PlotSeries s;
  s.title = title;
  s.spec = "using 1:2:3 with boxes fill solid 0.6 border lc rgb 'black'";
  if (values.empty()) {
    s.rows.push_back({0.0, 0.0, 1.0});
    return s;
  }
  const double lo = *std::min_element(values.begin(), values.end());
  const double hi = *std::max_element(values.begin(), values.end());
  const int bins =
      std::clamp(static_cast<int>(std::sqrt(static_cast<double>(values.size()))) + 1, 5, 40);
  const double width = hi > lo ? (hi - lo) / bins : 1.0;
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (double v : values)
    ++count[static_cast<std::size_t>(std::clamp(static_cast<int>((v - lo) / width), 0, bins - 1))];
  for (int b = 0; b < bins; ++b) {
    s.rows.push_back(
        {lo + (b + 0.5) * width, static_cast<double>(count[static_cast<std::size_t>(b)]), width});
  }
  return s;
}

std::vector<std::string> report_run(const fs::path& dir, const fs::path& out) {
  const Table truth = read_csv(dir / "truth.csv");
  const int t_col = truth.column("t_s"), id_col = truth.column("id"), x_col = truth.column("x_m"),
            y_col = truth.column("y_m");
  if (t_col < 0 || id_col < 0 || x_col < 0 || y_col < 0) {
    throw std::runtime_error((dir / "truth.csv").string() + " lacks the columns t_s, id, x_m, y_m");
  }
  std::map<std::string, std::vector<std::array<double, 2>>> tracks;
  std::map<double, int> under_way;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& r : truth.rows) {
    double t = 0, x = 0, y = 0;
    if (r.size() < truth.header.size() || !as_number(r[static_cast<std::size_t>(t_col)], t) ||
        !as_number(r[static_cast<std::size_t>(x_col)], x) ||
        !as_number(r[static_cast<std::size_t>(y_col)], y)) {
      continue;
    }
    tracks[r[static_cast<std::size_t>(id_col)]].push_back({x, y});
    ++under_way[t];
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (tracks.empty())
    throw std::runtime_error((dir / "truth.csv").string() + " holds no vessel positions");
  std::vector<std::string> written;
  // Maps keep one metre one metre both ways: the picture takes the network's aspect ratio.
  const double aspect = std::clamp((x1 - x0) / std::max(1.0, y1 - y0), 0.3, 3.0);
  auto draw = [&](PlotFigure f, const std::string& name) {
    if (f.equal_axes) {
      f.height_px = 900;
      f.width_px = static_cast<int>(std::clamp(250.0 + 750.0 * aspect, 600.0, 1600.0));
      f.settings.push_back("set xtics rotate by -30");
    }
    const std::string path = (out / name).string();
    io::write_plot_png(f, path);
    written.push_back(path);
  };

  PlotFigure tracks_plot{"Vessel tracks (" + std::to_string(tracks.size()) + " vessels)",
                         "x (m, east)",
                         "y (m, north)",
                         true,
                         {"set key off", "set palette rgbformulae 33,13,10", "unset colorbox"},
                         {}};
  PlotSeries lines{"", "using 1:2:3 with lines lw 1.5 lc palette", {}};
  int k = 0;
  for (const auto& [id, points] : tracks) {
    for (const auto& p : points) lines.rows.push_back({p[0], p[1], static_cast<double>(k % 17)});
    lines.rows.push_back({});
    ++k;
  }
  tracks_plot.series.push_back(std::move(lines));
  draw(tracks_plot, "tracks.png");

  // Traffic density: vessel-seconds spent in each cell (about 80 cells across the network).
  const double cell_m = std::max(10.0, std::ceil(std::max(x1 - x0, y1 - y0) / 80.0 / 10.0) * 10.0);
  const int nx = static_cast<int>((x1 - x0) / cell_m) + 1,
            ny = static_cast<int>((y1 - y0) / cell_m) + 1;
  std::vector<double> cells(static_cast<std::size_t>(nx * ny), 0.0);
  const double interval_s =
      under_way.size() > 1 ? std::next(under_way.begin())->first - under_way.begin()->first : 1.0;
  for (const auto& [id, points] : tracks) {
    for (const auto& p : points) {
      const int i = static_cast<int>((p[0] - x0) / cell_m),
                j = static_cast<int>((p[1] - y0) / cell_m);
      cells[static_cast<std::size_t>(j * nx + i)] += interval_s;
    }
  }
  PlotFigure density{"Traffic density (vessel-seconds per " +
                         std::to_string(static_cast<int>(cell_m)) + " m cell)",
                     "x (m, east)",
                     "y (m, north)",
                     true,
                     {"set logscale cb", "set cblabel \"vessel-seconds\"",
                      "set palette rgbformulae 22,13,-31", "set key off", "set grid front"},
                     {}};
  PlotSeries image{"", "using 1:2:3 with image", {}};
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double v = cells[static_cast<std::size_t>(j * nx + i)];
      image.rows.push_back({x0 + (i + 0.5) * cell_m, y0 + (j + 0.5) * cell_m, v > 0 ? v : NAN});
    }
    image.rows.push_back({});
  }
  density.series.push_back(std::move(image));
  draw(density, "density.png");

  PlotFigure busy{"Vessels under way", "simulated time (s)", "vessels", false, {"set key off"}, {}};
  PlotSeries count{"", "using 1:2 with steps lw 2", {}};
  for (const auto& [t, n] : under_way) count.rows.push_back({t, static_cast<double>(n)});
  busy.series.push_back(std::move(count));
  draw(busy, "under_way.png");

  std::ifstream in(dir / "summary.json");
  nlohmann::json summary;
  if (in) summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_object() && summary.contains("trips")) {
    std::vector<double> travel_min, waiting_min;
    for (const auto& trip : summary["trips"]) {
      travel_min.push_back(trip.value("travel_s", 0.0) / 60.0);
      waiting_min.push_back(trip.value("waiting_s", 0.0) / 60.0);
    }
    const std::string n = " (" + std::to_string(travel_min.size()) + " arrived vessels)";
    draw(PlotFigure{"Travel time distribution" + n,
                    "travel time (min)",
                    "vessels",
                    false,
                    {"set key off", "set yrange [0:*]"},
                    {histogram(travel_min, "")}},
         "travel_time.png");
    draw(PlotFigure{"Waiting time distribution" + n,
                    "time nearly stopped (min)",
                    "vessels",
                    false,
                    {"set key off", "set yrange [0:*]"},
                    {histogram(waiting_min, "")}},
         "waiting_time.png");
  }
  return written;
}

std::vector<std::string> report_sweep(const fs::path& dir, const fs::path& out) {
  const Table t = read_csv(dir / "summary.csv");
  std::ifstream in(dir / "sweep.json");
  const nlohmann::json sweep = nlohmann::json::parse(in, nullptr, false);
  if (!sweep.is_object() || !sweep.contains("parameters")) {
    throw std::runtime_error((dir / "sweep.json").string() + " is missing or unreadable");
  }
  std::vector<std::string> params;
  for (const auto& p : sweep["parameters"]) params.push_back(p.value("name", ""));
  const int status_col = t.column("status");
  std::vector<std::string> metrics;
  for (const auto& h : t.header) {
    const bool fixed = h == "vessels_departed" || h == "vessels_arrived" ||
                       h == "vessels_under_way_max" || h == "travel_time_mean_s" ||
                       h == "waiting_time_mean_s";
    if (fixed || h.rfind("observers.", 0) == 0) metrics.push_back(h);
  }
  std::vector<std::string> written;
  for (const auto& p : params) {
    const int pc = t.column(p);
    if (pc < 0) continue;
    for (const auto& m : metrics) {
      const int mc = t.column(m);
      PlotSeries runs{"runs", "using 1:2 with points pt 7 ps 1.2", {}};
      std::map<double, std::pair<double, int>> by_value;
      for (const auto& r : t.rows) {
        double x = 0, y = 0;
        if (r.size() != t.header.size() || r[static_cast<std::size_t>(status_col)] != "ok" ||
            !as_number(r[static_cast<std::size_t>(pc)], x) ||
            !as_number(r[static_cast<std::size_t>(mc)], y)) {
          continue;
        }
        runs.rows.push_back({x, y});
        by_value[x].first += y;
        ++by_value[x].second;
      }
      if (runs.rows.empty()) continue;  // a non-numeric parameter or metric
      PlotSeries mean{"mean over the other parameters", "using 1:2 with linespoints lw 2 pt 5", {}};
      for (const auto& [x, sum] : by_value) mean.rows.push_back({x, sum.first / sum.second});
      PlotFigure f{m + " against " + p + " (" + std::to_string(runs.rows.size()) + " ok runs)",
                   p,
                   m,
                   false,
                   {"set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05",
                    "set key inside top left box opaque"},
                   {runs, mean}};
      const std::string path = (out / (file_name(m) + "_vs_" + file_name(p) + ".png")).string();
      io::write_plot_png(f, path);
      written.push_back(path);
    }
  }
  if (written.empty())
    throw std::runtime_error((dir / "summary.csv").string() +
                             " has no ok run with numeric values to plot");
  return written;
}

}  // namespace

int report_command(const std::vector<std::string>& args) {
  if (args.size() != 1) throw std::invalid_argument("vwsim report needs exactly one directory");
  const fs::path dir = args[0];
  const fs::path out = dir / "report";
  std::vector<std::string> written;
  try {
    if (fs::exists(dir / "summary.csv")) {
      fs::create_directories(out);
      written = report_sweep(dir, out);
    } else if (fs::exists(dir / "truth.csv")) {
      fs::create_directories(out);
      written = report_run(dir, out);
    } else {
      std::fprintf(stderr,
                   "vwsim: %s is neither a run (truth.csv) nor a sweep (summary.csv) directory\n",
                   dir.string().c_str());
      return 1;
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "vwsim: report failed: %s\n", e.what());
    return 1;
  }
  std::printf("vwsim: report of %s: %zu plots\n", dir.string().c_str(), written.size());
  for (const auto& w : written) std::printf("  %s\n", w.c_str());
  return 0;
}

}  // namespace vw::app

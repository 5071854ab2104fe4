#include "app/score_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <stdexcept>

#include "app/score_sensor_coverage.h"
#include "core/strict_number.h"
#include "scenario/scenario.h"
#include "score/csv_line.h"
#include "score/score_report.h"
#include "score/track_file_reader.h"

namespace vw::app {
namespace {

namespace fs = std::filesystem;

// id,mmsi lines (a header line is allowed).
std::map<std::string, std::uint32_t> read_mmsi_map(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the MMSI map");
  std::map<std::string, std::uint32_t> out;
  std::string line;
  std::vector<std::string_view> f;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    score::split_csv_line(line, f);
    if (f.size() == 1 && f[0].empty()) continue;
    double m = 0;
    if (f.size() != 2 || !score::read_number(f[1], m) || m < 0 || m > 999999999) {
      if (line_no == 1) continue;  // header
      throw std::runtime_error(path + ": line " + std::to_string(line_no) +
                               ": expected 'vessel_id,mmsi'");
    }
    out[std::string(f[0])] = static_cast<std::uint32_t>(m);
  }
  return out;
}

}  // namespace

int score_command(const std::vector<std::string>& args) {
  std::string run_dir, out_dir, scenario_file, coverage = "auto", start_utc;
  std::vector<std::string> track_files, limit_area_files, report_area_files;
  std::string mmsi_map;
  bool plots = true;
  double ais_window_s = 30.0, target_height_m = 5.0;
  score::ScoreOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    auto positive = [&](double low) {
      const double v = core::parse_cli_number(a, value());
      if (!(v >= low)) throw std::invalid_argument(a + " must be at least " + std::to_string(low));
      return v;
    };
    if (a == "--tracks") {
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0)
        track_files.push_back(args[++i]);
      if (track_files.empty()) throw std::invalid_argument("--tracks needs at least one file");
    } else if (a == "--out") {
      out_dir = value();
    } else if (a == "--scenario") {
      scenario_file = value();
    } else if (a == "--gate") {
      options.gate_m = positive(1e-3);
    } else if (a == "--gospa-c") {
      options.gospa_c_m = positive(1e-3);
    } else if (a == "--gospa-p") {
      options.gospa_p = positive(1.0);
    } else if (a == "--switch-penalty") {
      options.switch_penalty_m = positive(0.0);
    } else if (a == "--max-gap") {
      options.max_gap_s = positive(0.0);
    } else if (a == "--hold") {
      options.hold_s = positive(0.0);
    } else if (a == "--step") {
      options.step_s = positive(0.0);
    } else if (a == "--coverage") {
      coverage = value();
      if (coverage.find(':') != std::string::npos) {
        score::parse_sensor_choices(coverage);  // checked now, before anything is read
      } else if (coverage != "auto" && coverage != "all" && coverage != "radar" &&
                 coverage != "ais" && coverage != "radar+ais") {
        throw std::invalid_argument(
            "--coverage must be auto, all, radar, ais, radar+ais or a list radar:ID,ais:STATION");
      }
    } else if (a == "--ais-window") {
      ais_window_s = positive(0.0);
    } else if (a == "--target-height") {
      target_height_m = positive(0.0);
    } else if (a == "--coverage-area") {
      limit_area_files.push_back(value());
    } else if (a == "--areas") {
      report_area_files.push_back(value());
    } else if (a == "--mmsi-map") {
      mmsi_map = value();
    } else if (a == "--own-ship") {
      options.own_ship_id = value();
    } else if (a == "--start-utc") {
      start_utc = value();
    } else if (a == "--no-plots") {
      plots = false;
    } else if (a.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option " + a);
    } else if (run_dir.empty()) {
      run_dir = a;
    } else {
      throw std::invalid_argument("more than one run folder given: " + run_dir + ", " + a);
    }
  }
  if (run_dir.empty()) throw std::invalid_argument("vwsim score needs a run folder");
  if (track_files.empty()) throw std::invalid_argument("vwsim score needs --tracks FILE...");
  if (out_dir.empty()) out_dir = (fs::path(run_dir) / "score").string();

  // Everything is read and checked before any output is written.
  score::TrackReadContext context;
  nlohmann::json radar, stations;
  std::optional<scenario::Scenario> scen;
  if (!scenario_file.empty()) {
    scen = scenario::read_scenario_file(scenario_file);
    context.start_utc_s = scen->start_utc_s;
    radar = scen->sections.radar;
    stations = scen->sections.shore_stations;
  }
  const fs::path summary_path = fs::path(run_dir) / "summary.json";
  if (std::ifstream summary(summary_path); summary) {
    try {
      const auto j = nlohmann::json::parse(summary);
      // A real-time run stamped its outputs with the wall clock's UTC.
      if (j.contains("real_time") && j["real_time"].contains("start_utc_s"))
        context.start_utc_s = j["real_time"]["start_utc_s"].get<double>();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(summary_path.string() + ": not a run summary: " + e.what());
    }
  }
  if (!start_utc.empty()) {
    try {
      context.start_utc_s = scenario::parse_utc_iso8601(start_utc);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("--start-utc must be YYYY-MM-DDThh:mm:ss[.fff]Z");
    }
  }
  const std::string scenario_name = scenario_file.empty() ? "(no --scenario)" : scenario_file;
  std::vector<score::CoverageCircle> radar_circles =
      score::radar_range_circles(radar, scenario_file);
  std::vector<score::CoverageCircle> ais_circles =
      score::ais_receiver_circles(stations, scenario_file);
  if (radar.is_object()) {
    for (const auto& site : radar.value("sites", nlohmann::json::array())) {
      if (site.contains("sac") && site.contains("sic") && site["sac"].is_number_integer() &&
          site["sic"].is_number_integer() && site.contains("lat_deg") && site.contains("lon_deg"))
        context.radar_sites[{site["sac"].get<int>(), site["sic"].get<int>()}] = {
            site["lat_deg"].get<double>(), site["lon_deg"].get<double>()};
    }
  }
  if (!mmsi_map.empty()) options.mmsi_of_vessel = read_mmsi_map(mmsi_map);
  score::ScoreInputs inputs;
  inputs.run_dir = run_dir;
  inputs.truth_file = (fs::path(run_dir) / "truth.csv").string();
  const score::TruthTable truth = score::read_truth_csv(inputs.truth_file);
  for (const std::string& f : track_files)
    inputs.tracks.push_back(score::read_track_file(f, context));
  std::vector<std::string> coverage_notes;
  std::shared_ptr<score::SensorCoverage> sensors;
  // auto: the radars whose SAC/SIC the CAT010 tracks carry, when every file has them.
  if (coverage == "auto" && scen && !radar_circles.empty()) {
    std::set<std::pair<int, int>> sources;
    bool all_cat010 = true;
    for (const auto& f : inputs.tracks) {
      all_cat010 = all_cat010 && !f.cat010_sources.empty();
      sources.insert(f.cat010_sources.begin(), f.cat010_sources.end());
    }
    std::vector<std::pair<int, int>> unmatched;
    const auto chosen = all_cat010 ? radars_of_sources(*scen, sources, unmatched)
                                   : std::vector<score::SensorChoice>{};
    if (all_cat010 && unmatched.empty() && !chosen.empty()) {
      coverage.clear();
      for (const auto& c : chosen) coverage += (coverage.empty() ? "radar:" : ",radar:") + c.id;
    } else if (all_cat010 && !unmatched.empty()) {
      coverage_notes.push_back("coverage: SAC/SIC " + std::to_string(unmatched.front().first) +
                               "/" + std::to_string(unmatched.front().second) +
                               " of the tracks is no radar site of " + scenario_name +
                               "; scoring against every site's range circle");
    }
  }
  if (coverage == "auto") coverage = radar_circles.empty() ? "all" : "radar";
  auto& spec = options.coverage;
  spec.description = coverage;
  if (coverage == "radar" || coverage == "radar+ais") {
    if (radar_circles.empty())
      throw std::invalid_argument("--coverage " + coverage + ": " + scenario_name +
                                  " has no radar sites (give the run's scenario with --scenario)");
    spec.circles.insert(spec.circles.end(), radar_circles.begin(), radar_circles.end());
  }
  if (coverage == "ais" || coverage == "radar+ais") {
    if (ais_circles.empty())
      throw std::invalid_argument("--coverage " + coverage + ": " + scenario_name +
                                  " has no shore station with an AIS receiver");
    spec.circles.insert(spec.circles.end(), ais_circles.begin(), ais_circles.end());
  }
  if (coverage.find(':') != std::string::npos) {
    if (!scen)
      throw std::invalid_argument("--coverage " + coverage +
                                  " needs the run's scenario (--scenario FILE)");
    SensorCoverageRequest request;
    request.run_dir = run_dir;
    request.sensors = score::parse_sensor_choices(coverage);
    request.start_utc_s = context.start_utc_s;
    request.ais_window_s = ais_window_s;
    request.default_height_m = target_height_m;
    request.mmsi_of_vessel = options.mmsi_of_vessel;
    sensors = build_sensor_coverage(*scen, request, truth);
    for (const std::string& w : sensors->warnings()) coverage_notes.push_back(w);
    spec.description = coverage;
    spec.sensors = [sensors](std::size_t step, std::size_t point) {
      return sensors->covers(step, point);
    };
  }
  for (const std::string& f : limit_area_files) {
    for (auto& a : score::read_area_file(f)) spec.limit_areas.push_back(std::move(a));
    spec.description += "+area";
  }
  for (const std::string& f : report_area_files) {
    for (auto& a : score::read_area_file(f)) spec.report_areas.push_back(std::move(a));
  }

  inputs.options = options;
  score::ScoreResult result = score::score_tracks(truth, inputs.tracks, options);
  if (sensors)
    for (const std::string& w : sensors->silent_sensors()) coverage_notes.push_back(w);
  result.warnings.insert(result.warnings.begin(), coverage_notes.begin(), coverage_notes.end());
  const auto written = score::write_score(inputs, result, out_dir, plots);

  for (const std::string& w : result.warnings)
    std::fprintf(stderr, "vwsim score: warning: %s\n", w.c_str());
  for (const auto& f : inputs.tracks) {
    if (f.partial)
      std::fprintf(stderr, "vwsim score: warning: %s: read up to %s; the score is partial\n",
                   f.file.c_str(), f.partial->where.c_str());
  }
  const nlohmann::json siap = score::siap_json(result.all);
  auto show = [](const nlohmann::json& v) {
    return v.is_null() ? std::string("n/a") : std::to_string(v.get<double>());
  };
  std::printf(
      "vwsim score: %zu steps, %ld tracks: completeness %s, ambiguity %s, spuriousness %s, "
      "positional accuracy %s m\n  results: %s\n",
      result.steps.size(), result.tracks_read, show(siap["completeness"]).c_str(),
      show(siap["ambiguity"]).c_str(), show(siap["spuriousness"]).c_str(),
      show(siap["positional_accuracy_m"]).c_str(), written.front().c_str());
  return 0;
}

}  // namespace vw::app

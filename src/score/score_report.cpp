#include "score/score_report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/plot_figure.h"

namespace vw::score {
namespace {

nlohmann::json ratio(double a, double b) {
  return b > 0 ? nlohmann::json(a / b) : nlohmann::json();
}

nlohmann::json latency_json(const SiapSums& s) {
  std::vector<double> v = s.latencies_s;
  std::sort(v.begin(), v.end());
  nlohmann::json j = {{"tracked_truths", v.size()}, {"never_tracked", s.never_tracked}};
  if (v.empty()) {
    j["mean"] = j["median"] = j["max"] = nullptr;
    return j;
  }
  double sum = 0;
  for (double x : v) sum += x;
  j["mean"] = sum / static_cast<double>(v.size());
  j["median"] = v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
  j["max"] = v.back();
  return j;
}

}  // namespace

nlohmann::json siap_json(const SiapSums& s) {
  nlohmann::json j;
  j["completeness"] = ratio(s.tracked_truth_steps, s.truth_steps);
  j["ambiguity"] = ratio(s.assigned_track_steps, s.tracked_truth_steps);
  j["spuriousness"] =
      s.has_false_tracks ? ratio(s.false_track_steps, s.track_steps) : nlohmann::json();
  j["positional_accuracy_m"] = ratio(s.position_error_sum_m, s.assigned_track_steps);
  j["velocity_accuracy_mps"] = ratio(s.velocity_error_sum_mps, s.velocity_pairs);
  const double ided = s.id_correct + s.id_incorrect;
  j["id"] = {{"correct", s.id_correct},
             {"incorrect", s.id_incorrect},
             {"without_mmsi", s.id_unknown},
             {"correctness", ratio(s.id_correct, ided)}};
  j["counts"] = {{"truth_steps", s.truth_steps},
                 {"tracked_truth_steps", s.tracked_truth_steps},
                 {"assigned_track_steps", s.assigned_track_steps}};
  if (s.has_false_tracks) {
    j["counts"]["track_steps"] = s.track_steps;
    j["counts"]["false_track_steps"] = s.false_track_steps;
  }
  if (s.has_truth_figures) {
    j["track_number_change_rate_per_s"] = ratio(s.track_number_changes, s.tracked_time_s);
    j["track_number_changes"] = s.track_number_changes;
    j["longest_track_segment"] = ratio(s.longest_segment_sum_s, s.truth_time_s);
    j["truths"] = s.truths;
    j["truth_time_s"] = s.truth_time_s;
    j["tracked_time_s"] = s.tracked_time_s;
    j["latency_s"] = latency_json(s);
  }
  return j;
}

nlohmann::json score_json(const ScoreInputs& in, const ScoreResult& r) {
  nlohmann::json j;
  j["format"] = "vwsim-score-1";
  j["run_dir"] = in.run_dir;
  j["truth"] = in.truth_file;
  j["tracks"] = nlohmann::json::array();
  nlohmann::json partial_at = nlohmann::json::array();
  for (const TrackFile& f : in.tracks) {
    nlohmann::json t = {{"file", f.file}, {"format", f.format}, {"reports", f.samples.size()}};
    t["partial"] = f.partial ? nlohmann::json(f.partial->where) : nlohmann::json();
    if (f.partial) partial_at.push_back(f.file + ": " + f.partial->where);
    j["tracks"].push_back(t);
  }
  j["partial"] = !partial_at.empty();
  j["partial_where"] = partial_at;
  const ScoreOptions& o = in.options;
  j["parameters"] = {{"association",
                      "gated optimal assignment (Hungarian), then left-over tracks "
                      "to the nearest truth within the gate"},
                     {"gate_m", o.gate_m},
                     {"gospa_c_m", o.gospa_c_m},
                     {"gospa_p", o.gospa_p},
                     {"gospa_alpha", 2},
                     {"switch_penalty_m", o.switch_penalty_m},
                     {"max_gap_s", o.max_gap_s},
                     {"hold_s", o.hold_s},
                     {"step_s", r.step_s}};
  nlohmann::json circles = nlohmann::json::array(), limits = nlohmann::json::array(),
                 areas = nlohmann::json::array();
  for (const CoverageCircle& c : o.coverage.circles) {
    nlohmann::json k = {{"name", c.name}, {"radius_m", c.radius_m}};
    if (c.vessel_id.empty())
      k["lat_deg"] = c.lat_deg, k["lon_deg"] = c.lon_deg;
    else
      k["vessel_id"] = c.vessel_id;
    circles.push_back(k);
  }
  for (const NamedArea& a : o.coverage.limit_areas) limits.push_back(a.name);
  for (const NamedArea& a : o.coverage.report_areas) areas.push_back(a.name);
  j["coverage"] = {{"rule", o.coverage.description},
                   {"circles", circles},
                   {"limit_areas", limits},
                   {"report_areas", areas}};
  j["time"] = {{"steps", r.steps.size()},
               {"first_s", r.steps.empty() ? 0.0 : r.steps.front().t_s},
               {"last_s", r.steps.empty() ? 0.0 : r.steps.back().t_s}};
  j["tracks_read"] = r.tracks_read;
  j["reports_used"] = r.samples_used;
  j["siap"] = siap_json(r.all);
  double gospa = 0, gospa_max = 0, ospa = 0, ospa_max = 0, loc = 0, missed = 0, falses = 0, sw = 0;
  for (const StepScore& s : r.steps) {
    gospa += s.gospa_m, ospa += s.ospa_m;
    gospa_max = std::max(gospa_max, s.gospa_m), ospa_max = std::max(ospa_max, s.ospa_m);
    loc += s.gospa_localisation, missed += s.gospa_missed, falses += s.gospa_false,
        sw += s.gospa_switches;
  }
  const double n = static_cast<double>(r.steps.size());
  j["gospa"] = {{"mean_m", ratio(gospa, n)}, {"max_m", gospa_max},  {"localisation_sum", loc},
                {"missed_sum", missed},      {"false_sum", falses}, {"switches_sum", sw}};
  j["ospa"] = {{"mean_m", ratio(ospa, n)}, {"max_m", ospa_max}};
  j["by_type"] = nlohmann::json::object();
  for (const auto& [type, sums] : r.by_type) {
    if (sums.truth_steps > 0) j["by_type"][type] = siap_json(sums);
  }
  j["by_area"] = nlohmann::json::object();
  for (const auto& [name, sums] : r.by_area) j["by_area"][name] = siap_json(sums);
  j["warnings"] = r.warnings;
  return j;
}

std::vector<std::string> write_score(const ScoreInputs& in, const ScoreResult& r,
                                     const std::string& out_dir, bool plots) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  std::vector<std::string> written;
  const std::string json_path = (fs::path(out_dir) / "score.json").string();
  {
    std::ofstream out(json_path);
    out << score_json(in, r).dump(2) << "\n";
    if (!out) throw std::runtime_error(json_path + ": cannot write the score");
  }
  written.push_back(json_path);
  const std::string csv_path = (fs::path(out_dir) / "score_over_time.csv").string();
  {
    std::FILE* f = std::fopen(csv_path.c_str(), "w");
    if (!f) throw std::runtime_error(csv_path + ": cannot write the score over time");
    std::fputs(
        "t_s,truths,truths_tracked,tracks,tracks_assigned,false_tracks,completeness,"
        "spuriousness,position_error_m,gospa_m,gospa_missed,gospa_false,gospa_switches,"
        "ospa_m\n",
        f);
    for (const StepScore& s : r.steps) {
      const int false_tracks = s.tracks - s.tracks_assigned;
      std::fprintf(f, "%.3f,%d,%d,%d,%d,%d,", s.t_s, s.truths, s.truths_tracked, s.tracks,
                   s.tracks_assigned, false_tracks);
      if (s.truths)
        std::fprintf(f, "%.6f,", static_cast<double>(s.truths_tracked) / s.truths);
      else
        std::fputs(",", f);
      if (s.tracks)
        std::fprintf(f, "%.6f,", static_cast<double>(false_tracks) / s.tracks);
      else
        std::fputs(",", f);
      if (s.tracks_assigned)
        std::fprintf(f, "%.3f,", s.position_error_sum_m / s.tracks_assigned);
      else
        std::fputs(",", f);
      std::fprintf(f, "%.3f,%.0f,%.0f,%.1f,%.3f\n", s.gospa_m, s.gospa_missed, s.gospa_false,
                   s.gospa_switches, s.ospa_m);
    }
    if (std::fclose(f) != 0) throw std::runtime_error(csv_path + ": writing failed");
  }
  written.push_back(csv_path);
  if (!plots) return written;
  io::PlotSeries completeness{"completeness", "using 1:2 with lines lw 2", {}};
  io::PlotSeries spuriousness{"spuriousness", "using 1:2 with lines lw 2", {}};
  io::PlotSeries gospa{"GOSPA", "using 1:2 with lines lw 2", {}};
  io::PlotSeries ospa{"OSPA", "using 1:2 with lines lw 2", {}};
  io::PlotSeries error{"mean position error", "using 1:2 with lines lw 2", {}};
  for (const StepScore& s : r.steps) {
    if (s.truths)
      completeness.rows.push_back({s.t_s, static_cast<double>(s.truths_tracked) / s.truths});
    if (s.tracks)
      spuriousness.rows.push_back(
          {s.t_s, static_cast<double>(s.tracks - s.tracks_assigned) / s.tracks});
    gospa.rows.push_back({s.t_s, s.gospa_m});
    ospa.rows.push_back({s.t_s, s.ospa_m});
    if (s.tracks_assigned)
      error.rows.push_back({s.t_s, s.position_error_sum_m / s.tracks_assigned});
  }
  auto empty_guard = [](io::PlotSeries& s) {
    if (s.rows.empty()) s.rows.push_back({0.0, 0.0});
  };
  for (io::PlotSeries* s : {&completeness, &spuriousness, &gospa, &ospa, &error}) empty_guard(*s);
  auto draw = [&](io::PlotFigure f, const std::string& name) {
    const std::string path = (fs::path(out_dir) / name).string();
    io::write_plot_png(f, path);
    written.push_back(path);
  };
  draw({"SIAP completeness and spuriousness per time step",
        "t (s)",
        "fraction",
        false,
        {"set yrange [0:1.05]", "set key outside bottom center horizontal"},
        {completeness, spuriousness}},
       "score_over_time.png");
  draw({"GOSPA (alpha 2, c " + std::to_string(static_cast<int>(in.options.gospa_c_m)) +
            " m) and OSPA per time step",
        "t (s)",
        "metres",
        false,
        {"set key outside bottom center horizontal"},
        {gospa, ospa}},
       "gospa_ospa.png");
  draw({"Mean position error of the assigned tracks",
        "t (s)",
        "metres",
        false,
        {"set key off"},
        {error}},
       "position_error.png");
  return written;
}

}  // namespace vw::score

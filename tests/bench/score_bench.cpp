// vwsim score on one hour of 1,000 vessels against 1,000 tracks (issue target: ≤ 10 s), read
// from CSV files as a user's would be. Prints the time of each phase; the baseline is reading
// the same two files line by line without parsing (the floor any scorer pays), quoted as a ratio.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "score/scorer.h"
#include "score/track_file_reader.h"
#include "score/truth_table.h"

namespace {

// CPU time of this process: the machines these run on are shared, wall time says little.
double cpu_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  const int vessels = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 3600;
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "vw_score_bench";
  fs::create_directories(dir);
  const std::string truth_path = (dir / "truth.csv").string(),
                    tracks_path = (dir / "tracks.csv").string();
  {
    // Vessels spread over 30 km × 30 km at 2–8 m/s on straight courses; tracks 10 m (1σ) off,
    // 3 % of reports missing, 20 false tracks at a time.
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 10.0);
    std::FILE* truth = std::fopen(truth_path.c_str(), "w");
    std::FILE* tracks = std::fopen(tracks_path.c_str(), "w");
    std::fputs("t_s,id,type,x_m,y_m,lat_deg,lon_deg,heading_deg,speed_mps,sog_mps,cog_deg\n",
               truth);
    std::fputs("t_s,id,lat_deg,lon_deg,sog_mps,cog_deg\n", tracks);
    std::vector<double> x(static_cast<std::size_t>(vessels)), y(x.size()), v(x.size()), c(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = 30000 * u(rng), y[i] = 30000 * u(rng), v[i] = 2 + 6 * u(rng), c[i] = 360 * u(rng);
    const double lat0 = 38.9, lon0 = -76.4, m_per_deg = 111195.08;
    for (int k = 0; k < steps; ++k) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        const double px = x[i] + v[i] * k * std::sin(c[i] * M_PI / 180);
        const double py = y[i] + v[i] * k * std::cos(c[i] * M_PI / 180);
        const double lat = lat0 + py / m_per_deg,
                     lon = lon0 + px / (m_per_deg * std::cos(lat0 * M_PI / 180));
        std::fprintf(truth, "%d.000,v%zu,cargo,%.3f,%.3f,%.8f,%.8f,%.4f,%.4f,%.4f,%.4f\n", k, i, px,
                     py, lat, lon, c[i], v[i], v[i], c[i]);
        if (u(rng) < 0.03) continue;
        std::fprintf(tracks, "%d.000,T%zu,%.8f,%.8f,%.3f,%.2f\n", k, i,
                     lat + noise(rng) / m_per_deg,
                     lon + noise(rng) / (m_per_deg * std::cos(lat0 * M_PI / 180)), v[i], c[i]);
      }
      // False tracks live a minute each, 20 at a time.
      for (int f = 0; f < 20; ++f)
        std::fprintf(tracks, "%d.000,F%d_%d,%.8f,%.8f,,\n", k, k / 60, f, lat0 + 0.3 * u(rng),
                     lon0 + 0.4 * u(rng));
    }
    std::fclose(truth);
    std::fclose(tracks);
  }
  struct Took {
    double cpu_s = 0, wall_s = 0;
  };
  auto timed = [](auto&& work, Took& took) {
    const double c0 = cpu_s();
    const auto w0 = Clock::now();
    work();
    took = {cpu_s() - c0, std::chrono::duration<double>(Clock::now() - w0).count()};
  };
  Took baseline, truth_took, tracks_took, score_took;
  std::size_t bytes = 0;
  timed(
      [&] {
        for (const std::string& p : {truth_path, tracks_path}) {
          std::ifstream in(p);
          std::string line;
          while (std::getline(in, line)) bytes += line.size();
        }
      },
      baseline);
  vw::score::TruthTable truth;
  std::vector<vw::score::TrackFile> tracks(1);
  vw::score::ScoreResult r;
  timed([&] { truth = vw::score::read_truth_csv(truth_path); }, truth_took);
  timed([&] { tracks[0] = vw::score::read_track_file(tracks_path, {}); }, tracks_took);
  timed([&] { r = vw::score::score_tracks(truth, tracks, vw::score::ScoreOptions{}); }, score_took);
  const double total = truth_took.cpu_s + tracks_took.cpu_s + score_took.cpu_s;
  std::printf("vw_score_bench: %d vessels x %d steps (%zu MB of CSV), %ld tracks (CPU s, wall s)\n",
              vessels, steps, bytes >> 20, r.tracks_read);
  std::printf("  baseline (getline of both files): %.2f (%.2f)\n", baseline.cpu_s, baseline.wall_s);
  std::printf(
      "  read truth.csv %.2f (%.2f), read tracks %.2f (%.2f), associate + metrics %.2f (%.2f)\n",
      truth_took.cpu_s, truth_took.wall_s, tracks_took.cpu_s, tracks_took.wall_s, score_took.cpu_s,
      score_took.wall_s);
  std::printf("  total %.2f CPU s (target 10 s: %.2f of it), %.1f x the baseline\n", total,
              total / 10.0, total / baseline.cpu_s);
  std::printf("  completeness %.4f, spuriousness %.4f, positional accuracy %.2f m\n",
              r.all.tracked_truth_steps / r.all.truth_steps,
              r.all.false_track_steps / r.all.track_steps,
              r.all.position_error_sum_m / r.all.assigned_track_steps);
  fs::remove_all(dir);
  return 0;
}

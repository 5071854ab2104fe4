// Radar processing benchmark (prints figures; docs/radar-processing.md §7). Times are thread
// CPU times.
//  1. video mode: one radar's revolutions (4096 spokes × 1024 cells, 10 km, every artefact, the
//     Chesapeake chart world or a synthetic coast, 300 vessels sailing) are rendered first; then
//     plot extraction + tracking + CAT010 encoding of each revolution (RadarProcessor, no
//     sockets or files) is timed, side by side with the rendering of the same revolution.
//     Then the same revolutions again, untimed, with the CAT010 pcap and the tracks CSV written
//     (to the temporary directory): their FNV-1a checksums are printed, so two builds can be
//     shown to give the same plots and tracks.
//  2. model mode: 20 shore sites and 2,000 vessels, 1 s steps, each site drawing the plots of
//     its swept sector, tracking them and encoding CAT010; CPU per simulated second against
//     the real time it stands for.
//   usage: vw_radar_processing_bench [world.json or "" for the default] [revolutions (8)]
//                                    [model simulated seconds (60)] [extra passes (0)]
//   Extra passes process the same revolutions again that many times, untimed, for a profiler
//   (`perf record`) to sample the processing rather than the rendering.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "core/random_stream.h"
#include "radar/radar_physics.h"
#include "radar/radar_processor.h"
#include "radar/radar_video.h"
#include "radar/radar_world.h"

using namespace vw::radar;

namespace {

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct Fleet {
  std::vector<VesselBox> boxes;
  std::vector<double> vx, vy;
  void sail(double dt) {
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      boxes[i].x_m += vx[i] * dt;
      boxes[i].y_m += vy[i] * dt;
    }
  }
  std::vector<ModelTarget> targets() const {
    std::vector<ModelTarget> t;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      t.push_back({boxes[i].x_m, boxes[i].y_m, vx[i], vy[i], boxes[i].superstructure_height_m,
                   boxes[i].rcs_m2});
    return t;
  }
};

Fleet make_fleet(int n, double x0, double y0, double radius_m, std::uint64_t seed) {
  vw::core::RandomStream rs(seed, "bench.processing.vessels");
  Fleet f;
  for (int i = 0; i < n; ++i) {
    const double r = radius_m * std::sqrt(rs.uniform()), a = rs.uniform(0, 2 * M_PI);
    VesselBox b;
    b.x_m = x0 + r * std::sin(a);
    b.y_m = y0 + r * std::cos(a);
    b.heading_rad = rs.uniform(0, 2 * M_PI);
    b.length_m = rs.uniform(10, 200);
    b.beam_m = b.length_m / 6.5;
    b.hull_height_m = std::max(1.0, 0.1 * b.length_m);
    b.superstructure_height_m = b.hull_height_m + rs.uniform(3, 30);
    b.superstructure_length_m = 0.25 * b.length_m;
    b.rcs_m2 = ship_rcs_m2(b.length_m, b.beam_m, b.length_m / 20, 9.41e9);
    const double speed = rs.uniform(1, 8);
    f.vx.push_back(speed * std::sin(b.heading_rad));
    f.vy.push_back(speed * std::cos(b.heading_rad));
    f.boxes.push_back(b);
  }
  return f;
}

// FNV-1a of a file's bytes.
std::uint64_t file_hash(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 14695981039346656037ull;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it)
    h = (h ^ static_cast<std::uint8_t>(*it)) * 1099511628211ull;
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string world_file =
      argc > 1 && argv[1][0] != 0
          ? argv[1]
          : std::string(VW_SOURCE_DIR) + "/sumo_net/charts/US4MD81M.world.json";
  const int revolutions = argc > 2 ? std::stoi(argv[2]) : 8;
  const double model_s = argc > 3 ? std::stod(argv[3]) : 60;
  const int extra_passes = argc > 4 ? std::stoi(argv[4]) : 0;
  RadarWorld world;
  double x0 = 0, y0 = 0;
  if (std::filesystem::exists(world_file)) {
    world = load_radar_world(world_file);
    x0 = 15000;  // in the bay just south of the Bay Bridge (as radar_bench)
    y0 = 64000;
    std::printf("world: Chesapeake Bay chart %s\n", world_file.c_str());
  } else {
    std::printf("world: open water (chart world not found at %s)\n", world_file.c_str());
  }
  auto scene = std::make_shared<const StaticScene>(world);

  // 1. Video mode.
  RadarParameters p;
  p.max_range_m = 10000;
  p.range_cells = 1024;
  p.antenna_height_m = 40;
  p.rotation_period_s = 2.0;
  RadarEffects fx;
  fx.sea_state = 3;
  fx.rain.push_back({x0 + 4000, y0 - 3000, 1500, 8});
  fx.interferers.push_back({x0 - 6000, y0 + 2000, 1300, 2.4, 110, 1.5, 3});
  Fleet fleet = make_fleet(300, x0, y0, 9500, 7);
  auto vessels = std::make_shared<VesselScene>();
  RadarVideo video(p, scene, vessels, fx, 1);
  video.set_antenna(x0, y0);
  const auto cells = static_cast<std::size_t>(p.azimuths) * static_cast<std::size_t>(p.range_cells);
  std::vector<std::vector<std::uint8_t>> revs(static_cast<std::size_t>(revolutions),
                                              std::vector<std::uint8_t>(cells));
  vessels->update(fleet.boxes);
  video.render(0, 1, 0, revs[0].data());  // static cache
  double render_ms = 0;
  for (int r = 0; r < revolutions; ++r) {
    vessels->update(fleet.boxes);
    const double t0 = cpu_ms();
    video.render(0, static_cast<std::uint32_t>(p.azimuths), static_cast<std::uint64_t>(r),
                 revs[static_cast<std::size_t>(r)].data());
    render_ms += cpu_ms() - t0;
    fleet.sail(p.rotation_period_s);
  }
  ProcessingConfig config;
  config.mode = ProcessingMode::kVideo;
  config.output.udp = false;
  const int steps_per_rev = 2;  // 1 s steps at 2 s per revolution
  const auto spokes_per_step = static_cast<std::uint32_t>(p.azimuths / steps_per_rev);
  // Every revolution through a processor; the CPU time of each.
  auto process_all = [&](RadarProcessor& processor) {
    processor.set_antenna(x0, y0, 0, -1, 0, 0);
    processor.start(0);
    std::vector<double> per_rev;
    for (int r = 0; r < revolutions; ++r) {
      const double t0 = cpu_ms();
      for (int k = 0; k < steps_per_rev; ++k) {
        const std::uint64_t first =
            static_cast<std::uint64_t>(r) * p.azimuths + k * spokes_per_step;
        processor.add_spokes(first, spokes_per_step,
                             revs[static_cast<std::size_t>(r)].data() +
                                 static_cast<std::size_t>(k) * spokes_per_step * p.range_cells);
        processor.end_step((r * steps_per_rev + k + 1) * 1.0, 1.7e9);
      }
      per_rev.push_back(cpu_ms() - t0);
    }
    return per_rev;
  };
  RadarProcessorSetup setup;
  setup.radar_id = "bench";
  RadarProcessor processor(config, p, scene, setup);
  const std::vector<double> per_rev = process_all(processor);
  for (int k = 0; k < extra_passes; ++k) {
    RadarProcessor again(config, p, scene, setup);
    process_all(again);
  }
  // The same again with the outputs written, for their checksums.
  const std::filesystem::path out_dir =
      std::filesystem::temp_directory_path() / "vw_radar_processing_bench";
  std::filesystem::create_directories(out_dir);
  ProcessingConfig written = config;
  written.output.pcap_file = "plots_tracks.pcap";
  written.output.tracks_csv = "tracks.csv";
  RadarProcessorSetup written_setup = setup;
  written_setup.out_dir = out_dir.string();
  {
    RadarProcessor checked(written, p, scene, written_setup);
    process_all(checked);
    checked.finish();
  }
  const std::uint64_t pcap_hash = file_hash(out_dir / "plots_tracks.pcap");
  const std::uint64_t csv_hash = file_hash(out_dir / "tracks.csv");
  const auto m = processor.metrics();
  double sum = 0;
  for (double v : per_rev) sum += v;
  const double best = *std::min_element(per_rev.begin(), per_rev.end());
  std::printf(
      "video mode, %d revolutions, 300 vessels, 4096 x 1024 cells:\n"
      "  extraction + tracking + CAT010: mean %.2f ms, best %.2f ms per revolution (target 2 ms)\n"
      "  rendering the same video:       mean %.2f ms per revolution (ratio %.3f)\n"
      "  %llu plots (%.0f per revolution), %llu detected cells, %llu clusters dropped, "
      "%llu tracks started, %llu confirmed\n",
      revolutions, sum / revolutions, best, render_ms / revolutions, sum / render_ms,
      static_cast<unsigned long long>(m["plots"].get<std::uint64_t>()),
      m["plots"].get<double>() / revolutions,
      static_cast<unsigned long long>(m["detected_cells"].get<std::uint64_t>()),
      static_cast<unsigned long long>(m["dropped_clusters"].get<std::uint64_t>()),
      static_cast<unsigned long long>(m["tracks_started"].get<std::uint64_t>()),
      static_cast<unsigned long long>(m["tracks_confirmed"].get<std::uint64_t>()));
  std::printf("  checksums (FNV-1a): CAT010 pcap %016llx, tracks CSV %016llx\n",
              static_cast<unsigned long long>(pcap_hash),
              static_cast<unsigned long long>(csv_hash));

  // 2. Model mode: 20 sites 3 km apart on a line through the bay, 2,000 vessels within 15 km.
  RadarParameters pm = p;
  pm.rotation_period_s = 2.5;
  Fleet many = make_fleet(2000, x0, y0, 15000, 11);
  std::vector<std::unique_ptr<RadarProcessor>> sites;
  ProcessingConfig mc;
  mc.mode = ProcessingMode::kModel;
  mc.output.udp = false;
  for (int k = 0; k < 20; ++k) {
    RadarProcessorSetup s;
    s.radar_id = "site" + std::to_string(k);
    s.sea_state = 3;
    sites.push_back(std::make_unique<RadarProcessor>(mc, pm, scene, s));
    sites.back()->set_antenna(x0 + (k % 5 - 2) * 3000.0, y0 + (k / 5 - 2) * 3000.0, 0, -1, 0, 0);
    sites.back()->start(0);
  }
  const double step_s = 1.0;
  double model_ms = 0, worst_step_ms = 0;
  std::uint64_t swept = 0;
  for (double t = step_s; t <= model_s; t += step_s) {
    many.sail(step_s);
    const double t0 = cpu_ms();
    const auto targets = many.targets();
    const auto due = static_cast<std::uint64_t>(t / pm.rotation_period_s * pm.azimuths);
    for (auto& s : sites) {
      s->sweep(swept, due - swept, targets, t);
      s->end_step(t, 1.7e9 + t);
    }
    swept = due;
    const double ms = cpu_ms() - t0;
    model_ms += ms;
    worst_step_ms = std::max(worst_step_ms, ms);
  }
  std::uint64_t plots = 0, confirmed = 0, false_plots = 0;
  for (const auto& s : sites) {
    const auto j = s->metrics();
    plots += j["plots"].get<std::uint64_t>();
    confirmed += j["tracks_confirmed"].get<std::uint64_t>();
    false_plots += j["false_plots"].get<std::uint64_t>();
  }
  std::printf(
      "model mode, 20 sites, 2000 vessels, %.0f s simulated in 1 s steps:\n"
      "  %.1f ms CPU per simulated second (worst step %.1f ms): %.1f x faster than real time on "
      "one core\n"
      "  %llu plots (%llu false), %llu tracks confirmed\n",
      model_s, model_ms / model_s, worst_step_ms, model_s * 1e3 / model_ms,
      static_cast<unsigned long long>(plots), static_cast<unsigned long long>(false_plots),
      static_cast<unsigned long long>(confirmed));
  return 0;
}

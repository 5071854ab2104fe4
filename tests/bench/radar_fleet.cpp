#include "radar_fleet.h"

#include <time.h>

#include <algorithm>
#include <barrier>
#include <chrono>
#include <climits>
#include <cmath>
#include <string>
#include <thread>

#include "protocols/asterix_cat240.h"

namespace vw::bench {

using radar::RadarParameters;
using radar::RadarVideo;
using radar::VesselBox;
namespace cat = protocols::cat240;
using WallClock = std::chrono::steady_clock;

struct RadarFleet::Radar {
  std::unique_ptr<RadarVideo> video;
  std::uint8_t sic = 0;
  std::uint64_t phase = 0;  // spokes: the radars do not all cross north together
  std::uint64_t emitted = 0;
  std::uint32_t sequence = 0;
  std::vector<std::uint8_t> spokes;
  std::uint64_t datagrams = 0, octets = 0;
};

namespace {

// The k-th point of a square spiral around the origin: (0,0), (1,0), (1,1), (0,1), (−1,1), …
void spiral(int k, int& i, int& j) {
  i = 0;
  j = 0;
  int step = 1, dir = 0, done = 0;
  while (done < k) {
    for (int rep = 0; rep < 2 && done < k; ++rep) {
      for (int s = 0; s < step && done < k; ++s, ++done) {
        static const int di[4] = {1, 0, -1, 0}, dj[4] = {0, 1, 0, -1};
        i += di[dir];
        j += dj[dir];
      }
      dir = (dir + 1) % 4;
    }
    ++step;
  }
}

// The spokes that came due by `t_s`, rendered and encoded as CAT240 (summary at north, one
// video message per spoke), as vwsim's radar observer does; the datagrams are counted, not sent.
void advance(RadarFleet::Radar& r, double t_s, const RadarParameters& p) {
  const auto azimuth_count = static_cast<std::uint64_t>(p.azimuths);
  const auto cell_count = static_cast<std::size_t>(p.range_cells);
  const auto due = r.phase + static_cast<std::uint64_t>(std::floor(
                                 t_s / p.rotation_period_s * static_cast<double>(azimuth_count)));
  while (r.emitted < due) {
    const std::uint64_t rev = r.emitted / azimuth_count;
    const auto s0 = static_cast<std::uint32_t>(r.emitted % azimuth_count);
    const auto n =
        static_cast<std::uint32_t>(std::min<std::uint64_t>(due - r.emitted, azimuth_count - s0));
    r.spokes.resize(static_cast<std::size_t>(n) * cell_count);
    r.video->render(s0, n, rev, r.spokes.data());
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t s = s0 + i;
      const double tod = std::fmod(
          43200.0 + (static_cast<double>(rev) + (s + 0.5) / static_cast<double>(azimuth_count)) *
                        p.rotation_period_s,
          86400.0);
      if (s == 0) {
        const auto summary = cat::encode_video_summary(
            {{1, r.sic}, "Virtual Waterway radar fleet " + std::to_string(r.sic), tod});
        ++r.datagrams;
        r.octets += summary.size();
      }
      cat::Spoke spoke;
      spoke.source = {1, r.sic};
      spoke.start_azimuth = cat::azimuth_from_acp(s, static_cast<std::uint32_t>(azimuth_count));
      spoke.end_azimuth = cat::azimuth_from_acp(s + 1, static_cast<std::uint32_t>(azimuth_count));
      spoke.cell_duration = p.cell_duration_fs();
      spoke.cell_duration_unit = cat::CellDurationUnit::kFemtoseconds;
      spoke.bits_per_cell = p.video_bits;
      spoke.cells = std::vector<std::uint8_t>(
          r.spokes.begin() + static_cast<std::ptrdiff_t>(i * cell_count),
          r.spokes.begin() + static_cast<std::ptrdiff_t>((i + 1) * cell_count));
      spoke.time_of_day_s = tod;
      const auto enc = cat::encode_video(spoke, r.sequence);
      r.sequence = enc.next_sequence_id;
      r.datagrams += enc.datagrams.size();
      for (const auto& d : enc.datagrams) r.octets += d.size();
    }
    r.emitted += n;
  }
}

double seconds(WallClock::duration d) { return std::chrono::duration<double>(d).count(); }

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace

RadarFleet::RadarFleet(FleetSetup setup)
    : setup_(std::move(setup)), vessel_scene_(std::make_shared<radar::VesselScene>()) {
  vessel_scene_->update(setup_.vessels);
}

RadarFleet::~RadarFleet() = default;

void RadarFleet::grow(int radars) {
  const auto first = static_cast<int>(radars_.size());
  if (radars <= first) return;
  radars_.resize(static_cast<std::size_t>(radars));
  // Built on all threads: each shore site traces its static echo cache once.
  auto build = [&](int id) {
    std::vector<std::uint8_t> one(static_cast<std::size_t>(setup_.parameters.range_cells));
    for (int k = first + id; k < radars; k += setup_.threads) {
      int i = 0, j = 0;
      spiral(k, i, j);
      auto r = std::make_unique<Radar>();
      r->video = std::make_unique<RadarVideo>(setup_.parameters, setup_.world, vessel_scene_,
                                              setup_.effects, 1000 + static_cast<std::uint64_t>(k));
      r->video->set_antenna(setup_.centre_x_m + i * setup_.site_spacing_m,
                            setup_.centre_y_m + j * setup_.site_spacing_m);
      r->video->render(0, 1, 0, one.data());  // builds the static cache
      r->sic = static_cast<std::uint8_t>(k % 256);
      r->phase = static_cast<std::uint64_t>(k) * 977u %
                 static_cast<std::uint64_t>(setup_.parameters.azimuths);
      radars_[static_cast<std::size_t>(k)] = std::move(r);
    }
  };
  std::vector<std::thread> pool;
  for (int id = 1; id < setup_.threads; ++id) pool.emplace_back(build, id);
  build(0);
  for (auto& t : pool) t.join();
}

FleetRun RadarFleet::run(int radars) {
  grow(radars);
  for (int k = 0; k < radars; ++k) {
    Radar& r = *radars_[static_cast<std::size_t>(k)];
    r.emitted = r.phase;
    r.sequence = 0;
    r.datagrams = r.octets = 0;
  }
  std::vector<VesselBox> boxes = setup_.vessels;
  vessel_scene_->update(boxes);
  const int steps = std::max(1, static_cast<int>(std::lround(setup_.simulated_s / setup_.step_s)));
  const int threads = setup_.threads;
  std::barrier sync(threads);
  std::vector<double> step_cpu_s(static_cast<std::size_t>(threads), 0.0),
      total_cpu_s(static_cast<std::size_t>(threads), 0.0);
  auto work = [&](int id, int step) {
    const double t_s = step * setup_.step_s, cpu0 = thread_cpu_s();
    for (int k = id; k < radars; k += threads)
      advance(*radars_[static_cast<std::size_t>(k)], t_s, setup_.parameters);
    step_cpu_s[static_cast<std::size_t>(id)] = thread_cpu_s() - cpu0;
    total_cpu_s[static_cast<std::size_t>(id)] += step_cpu_s[static_cast<std::size_t>(id)];
  };
  std::vector<std::thread> pool;
  for (int id = 1; id < threads; ++id) {
    pool.emplace_back([&, id] {
      for (int step = 1; step <= steps; ++step) {
        sync.arrive_and_wait();  // the scene is at this step
        work(id, step);
        sync.arrive_and_wait();  // every radar is done
      }
    });
  }
  FleetRun result;
  result.radars = radars;
  double busy_s = 0;
  const auto start = WallClock::now();
  for (int step = 1; step <= steps; ++step) {
    // A real-time run starts step k when the wall clock reaches its time, and must be done
    // before step k + 1 is due.
    const auto deadline = start + std::chrono::duration_cast<WallClock::duration>(
                                      std::chrono::duration<double>(step * setup_.step_s));
    std::this_thread::sleep_until(deadline);
    const auto begin = WallClock::now();
    for (VesselBox& b : boxes) {
      b.x_m += setup_.vessel_speed_mps * setup_.step_s * std::sin(b.heading_rad);
      b.y_m += setup_.vessel_speed_mps * setup_.step_s * std::cos(b.heading_rad);
    }
    vessel_scene_->update(boxes);
    sync.arrive_and_wait();
    work(0, step);
    sync.arrive_and_wait();
    const auto end = WallClock::now();
    busy_s += seconds(end - begin);
    result.max_lag_s = std::max(result.max_lag_s, seconds(end - deadline));
    for (const double c : step_cpu_s) result.max_step_cpu_s = std::max(result.max_step_cpu_s, c);
  }
  for (auto& t : pool) t.join();
  result.busy_fraction = busy_s / (steps * setup_.step_s);
  result.kept_up = result.max_lag_s < setup_.step_s;
  result.fits_cpu = result.max_step_cpu_s < setup_.step_s;
  for (const double c : total_cpu_s) result.cpu_fraction += c / (threads * steps * setup_.step_s);
  for (int k = 0; k < radars; ++k) {
    result.datagrams += radars_[static_cast<std::size_t>(k)]->datagrams;
    result.octets += radars_[static_cast<std::size_t>(k)]->octets;
  }
  return result;
}

int RadarFleet::largest_real_time(int first_guess, bool by_cpu, std::vector<FleetRun>& trials) {
  constexpr int kMaxRadars = 2000;  // 8 MB of static cache each
  int lo = 0, hi = INT_MAX, n = std::clamp(first_guess, 1, kMaxRadars);
  while (true) {
    const FleetRun r = run(n);
    trials.push_back(r);
    if (by_cpu ? r.fits_cpu : r.kept_up)
      lo = n;
    else
      hi = n;
    if (hi == INT_MAX) {
      if (n >= kMaxRadars) break;
      n = std::min(kMaxRadars, static_cast<int>(std::ceil(n * 1.1)));
    } else if (lo == 0) {
      if (n == 1) break;
      n = std::max(1, static_cast<int>(std::floor(n / 1.1)));
    } else {
      if (hi - lo <= std::max(2, lo / 50)) break;
      n = (lo + hi) / 2;
    }
  }
  return lo;
}

}  // namespace vw::bench

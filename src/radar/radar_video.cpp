#include "radar/radar_video.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <span>
#include <tuple>

#include "core/angles.h"
#include "core/random_stream.h"
#include "radar/radar_physics.h"
#include "radar/sea_spikes.h"
#include "radar/sea_texture.h"
#include "radar/video_counts.h"
#include "radar/x86_intrinsics.h"

namespace vw::radar {

using core::kPi;

namespace {

constexpr float kNegInf = -std::numeric_limits<float>::infinity();

// Where the compiler supports it, an AVX2 clone of the per-cell loops is picked at load time.
// No AVX-512 clone: AVX-512F brings FMA, and a contracted a·b + c rounds differently.
#if defined(VW_X86_INTRINSICS) && !defined(__clang__)
#define VW_CELL_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define VW_CELL_KERNEL
#endif

// a + b one cell at a time: the empty asm keeps the compiler from vectorising the loop it is in.
// Splats of a few cells into a row, each overlapping the one before by all but a cell or two,
// are faster so: a vector load that overlaps an earlier, not yet written vector store only in
// part waits for that store, where a scalar load takes the stored value as it is.
inline float scalar_sum(float a, float b) {
  float x = a + b;
#if defined(VW_X86_INTRINSICS)
  asm("" : "+x"(x));
#endif
  return x;
}

// Round to nearest (even) bfloat16: the upper half of the float.
VW_CELL_KERNEL void to_bfloat16(std::size_t n, const float* in, std::uint16_t* out) {
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(in[k]);
    out[k] = static_cast<std::uint16_t>((bits + 0x7FFFu + ((bits >> 16) & 1u)) >> 16);
  }
}

// Float rows of the static echoes while they are summed. Ray s writes row s and spreads its
// point echoes over rows s ± reach; a row is rounded into the bfloat16 cache as soon as the
// last ray that reaches it is done, so only 2·reach + 1 rows are live (in cache) instead of a
// whole revolution of floats. The first and last `reach` rows also get echoes across north;
// they are kept apart until the end. Each row marks the blocks of kDirtyBlock cells written:
// only those are cleared for reuse and rounded (the others are zero and hold no runs). Rows
// lie a cache line more than their cells apart: a point echo's column through hundreds of
// rows then falls into as many cache sets instead of the few a power-of-two stride hits.
class StaticRows {
 public:
  static constexpr std::uint32_t kDirtyBlock = 32;
  StaticRows(std::uint32_t azimuths, std::uint32_t cells, std::uint32_t reach)
      : a_(azimuths),
        n_(cells),
        stride_(cells + kPad),
        k_(reach),
        all_wrap_(azimuths <= 4 * reach + 2),
        words_((cells + 64 * kDirtyBlock - 1) / (64 * kDirtyBlock)),
        slot_(azimuths) {
    const std::size_t wrap_rows = all_wrap_ ? a_ : 2 * k_;
    for (std::uint32_t t = 0; t < a_; ++t) {
      std::size_t slot = 0;
      if (all_wrap_)
        slot = t;
      else if (t < k_)
        slot = t;
      else if (t + k_ >= a_)
        slot = t - (a_ - 2 * k_);
      else
        slot = wrap_rows + t % (2 * k_ + 1);  // ring
      slot_[t] = slot;
    }
    const std::size_t slots = wrap_rows + (all_wrap_ ? 0 : 2 * k_ + 1);
    cells_.assign(slots * stride_, 0.0f);
    dirty_.assign(slots * words_, 0);
  }
  float* row(std::uint32_t t) { return cells_.data() + slot_[t] * stride_; }
  // Cells [c0, c1) of row t are about to be written.
  void mark(std::uint32_t t, std::uint32_t c0, std::uint32_t c1) {
    if (c0 >= c1) return;
    std::uint64_t* words = dirty_.data() + slot_[t] * words_;
    for (std::uint32_t b = c0 / kDirtyBlock; b <= (c1 - 1) / kDirtyBlock; ++b)
      words[b / 64] |= std::uint64_t{1} << (b % 64);
  }
  // The runs of consecutive written blocks of row t: seg(c0, c1) for each, in order.
  template <class Segment>
  void written(std::uint32_t t, Segment&& seg) const {
    const std::uint64_t* words = dirty_.data() + slot_[t] * words_;
    const std::uint32_t blocks = words_ * 64;
    std::uint32_t b = 0;
    while (b < blocks) {
      while (b < blocks && !bit(words, b)) ++b;
      if (b >= blocks) break;
      const std::uint32_t b0 = b;
      while (b < blocks && bit(words, b)) ++b;
      seg(b0 * kDirtyBlock, std::min(n_, b * kDirtyBlock));
    }
  }
  // Before ray s: the row it is the first to reach starts empty.
  void begin_ray(std::uint32_t s) {
    if (!ring(s + k_)) return;
    float* r = row(s + k_);
    written(s + k_, [r](std::uint32_t c0, std::uint32_t c1) { std::fill(r + c0, r + c1, 0.0f); });
    std::fill_n(dirty_.data() + slot_[s + k_] * words_, words_, 0);
  }
  // After ray s: the row it was the last to reach is done: done(t, row).
  template <class Done>
  void end_ray(std::uint32_t s, Done&& done) {
    if (s >= k_ && ring(s - k_)) done(s - k_, row(s - k_));
  }
  // After the last ray: the rows across north.
  template <class Done>
  void finish(Done&& done) {
    for (std::uint32_t t = 0; t < a_; ++t) {
      if (!ring(t)) done(t, row(t));
    }
  }

 private:
  bool ring(std::uint32_t t) const { return !all_wrap_ && t >= k_ && t + k_ < a_; }
  static bool bit(const std::uint64_t* words, std::uint32_t b) {
    return (words[b / 64] >> (b % 64) & 1u) != 0;
  }
  static constexpr std::size_t kPad = 64 / sizeof(float);
  std::uint32_t a_, n_;
  std::size_t stride_;  // floats from a row to the next
  std::uint32_t k_;
  bool all_wrap_;
  std::uint32_t words_;               // of the written-block mask of a row
  std::vector<std::size_t> slot_;     // of each row
  std::vector<float> cells_;          // rows across north, then the ring
  std::vector<std::uint64_t> dirty_;  // written-block masks, per slot
};

struct StaticRun {
  std::uint32_t c0, c1;  // cells [c0, c1) of the spoke
  std::uint32_t value0;  // index of cell c0 in the values
};
struct RunSpan {
  std::uint32_t begin = 0, end = 0;  // a spoke's runs
};

// Appends the runs of non-zero cells [begin, n) of a row of bfloat16 (skipping zeros four at a
// time).
void append_runs(const std::uint16_t* row, std::uint32_t begin, std::uint32_t n,
                 std::vector<StaticRun>& runs, std::vector<std::uint16_t>& values) {
  const auto word = [row](std::uint32_t c) {
    std::uint64_t w;
    std::memcpy(&w, row + c, sizeof w);
    return w;
  };
  const auto has_zero = [](std::uint64_t w) {
    return ((w - 0x0001000100010001ull) & ~w & 0x8000800080008000ull) != 0;
  };
  std::uint32_t c = begin;
  while (c < n) {
    while (c + 4 <= n && word(c) == 0) c += 4;
    while (c < n && row[c] == 0) ++c;
    if (c >= n) break;
    const std::uint32_t c0 = c;
    while (c + 4 <= n && !has_zero(word(c))) c += 4;
    while (c < n && row[c] != 0) ++c;
    runs.push_back({c0, c, static_cast<std::uint32_t>(values.size())});
    values.insert(values.end(), row + c0, row + c);
  }
}

inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Static texture of land (trees, buildings): a fixed factor per 25 m square, log-normal-ish
// (±8 dB). A 32-bit hash of the square: it runs for every land cell of a static cache.
struct LandTexture {
  std::array<float, 256> factor{};
  LandTexture() {
    for (int i = 0; i < 256; ++i)
      factor[static_cast<std::size_t>(i)] =
          static_cast<float>(std::pow(10.0, (i / 255.0 - 0.5) * 1.6));
  }
  float operator()(double x_m, double y_m) const {
    // The offset keeps the truncation a floor anywhere on a chart (|x|, |y| < 25,000 km).
    const auto ix = static_cast<std::uint32_t>(static_cast<std::int64_t>(x_m * 0.04 + 1e6));
    const auto iy = static_cast<std::uint32_t>(static_cast<std::int64_t>(y_m * 0.04 + 1e6));
    std::uint32_t h = ix * 0x9E3779B1u ^ iy * 0x85EBCA77u;
    h ^= h >> 15;
    h *= 0x2C1B3C6Du;
    h ^= h >> 12;
    h *= 0x297A2D39u;
    return factor[h >> 24];
  }
};

// Where x·0.04 + 10^6 lies within ±2^31 (|x| below some 5·10^10 m), truncating it to 32 bits
// gives the 64-bit truncation's low half: the AVX2 land loop below may take it.
constexpr double kLandTexture32BitM = 5.0e10;

#if defined(VW_X86_INTRINSICS)
#define VW_LAND_AVX2 1
// row[c] += gain[c] · texture(x0 + d·dx, y0 + d·dy) with d = range[c], for every c in [c0, c1):
// LandTexture's operations on four cells at a time (the same double and float operations in
// the same order, no FMA).
__attribute__((target("avx2"))) void land_clutter_avx2(std::uint32_t c0, std::uint32_t c1,
                                                       const float* range, const float* gain,
                                                       double x0, double y0, double dx, double dy,
                                                       const float* factor, float* row) {
  const __m256d vx0 = _mm256_set1_pd(x0), vy0 = _mm256_set1_pd(y0);
  const __m256d vdx = _mm256_set1_pd(dx), vdy = _mm256_set1_pd(dy);
  const __m256d scale = _mm256_set1_pd(0.04), offset = _mm256_set1_pd(1e6);
  std::uint32_t c = c0;
  for (; c + 4 <= c1; c += 4) {
    const __m256d d = _mm256_cvtps_pd(_mm_loadu_ps(range + c));
    const __m256d x = _mm256_add_pd(vx0, _mm256_mul_pd(d, vdx));
    const __m256d y = _mm256_add_pd(vy0, _mm256_mul_pd(d, vdy));
    const __m128i ix = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(x, scale), offset));
    const __m128i iy = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(y, scale), offset));
    __m128i h = _mm_xor_si128(_mm_mullo_epi32(ix, _mm_set1_epi32(static_cast<int>(0x9E3779B1u))),
                              _mm_mullo_epi32(iy, _mm_set1_epi32(static_cast<int>(0x85EBCA77u))));
    h = _mm_xor_si128(h, _mm_srli_epi32(h, 15));
    h = _mm_mullo_epi32(h, _mm_set1_epi32(0x2C1B3C6D));
    h = _mm_xor_si128(h, _mm_srli_epi32(h, 12));
    h = _mm_mullo_epi32(h, _mm_set1_epi32(0x297A2D39));
    const __m128 f = _mm_i32gather_ps(factor, _mm_srli_epi32(h, 24), 4);
    _mm_storeu_ps(row + c,
                  _mm_add_ps(_mm_loadu_ps(row + c), _mm_mul_ps(_mm_loadu_ps(gain + c), f)));
  }
  for (; c < c1; ++c) {  // the last cells as LandTexture does them
    const double d = range[c];
    const auto ix =
        static_cast<std::uint32_t>(static_cast<std::int64_t>((x0 + d * dx) * 0.04 + 1e6));
    const auto iy =
        static_cast<std::uint32_t>(static_cast<std::int64_t>((y0 + d * dy) * 0.04 + 1e6));
    std::uint32_t h = ix * 0x9E3779B1u ^ iy * 0x85EBCA77u;
    h ^= h >> 15;
    h *= 0x2C1B3C6Du;
    h ^= h >> 12;
    h *= 0x297A2D39u;
    row[c] += gain[c] * factor[h >> 24];
  }
}
#endif

constexpr std::size_t kTableSize = 1 << 16;

struct Obstacle {
  float range_m;
  float max_e;  // highest elevation angle of static occluders up to here
};
struct Run {
  std::uint32_t c0, c1;
};
struct Mirror {
  float range_m = -1.0f;
  std::uint32_t wall = 0;
};
struct VesselEcho {
  std::uint32_t spoke;  // index into the traced window
  std::uint32_t cell;   // leading edge
  float range_m;
  float snr;
  std::uint32_t reach;  // largest spoke offset at which it still shows
};
struct SideEcho {
  std::int64_t spoke;  // window index of its group's middle spoke (may lie just outside)
  std::uint32_t cell;
  float snr;
  std::uint32_t reach;
};
struct RawHit {     // a vessel part's visible share on one sub-ray, before the radar equation
  std::uint32_t w;  // window index
  std::uint32_t vessel_part;
  float range_m, frac, aspect, reflect;
};
struct Occluder {
  float range_m;
  float max_e;
};

// An interferer seen from our antenna: its bearing, level, our one-way gain towards it per
// spoke, and its own one-way pattern tabulated by offset (interpolated): no transcendental
// functions per spoke.
struct InterfererView {
  double to_us_rad = 0;              // bearing from it to us
  double level = 0;                  // its main lobe into our main lobe, power over noise
  std::vector<float> our_gain;       // per spoke
  std::vector<float> their_pattern;  // one-way, |offset| from 0 to π
  double bins_per_rad = 0;
  double their_gain(double offset_rad) const {
    const double x = std::fabs(offset_rad) * bins_per_rad;
    const auto i = std::min(static_cast<std::size_t>(x), their_pattern.size() - 2);
    const double f = x - static_cast<double>(i);
    return their_pattern[i] + f * (their_pattern[i + 1] - their_pattern[i]);
  }
};
constexpr std::size_t kInterfererPatternBins = 4096;

// Tables that depend on a few parameters only are made once and shared by every radar of the
// process that needs them: many radars taking turns on a core then find them in cache.
struct DeviateTables {
  std::vector<float> noise, speckle;
};
struct SpokeDirections {
  std::vector<double> spoke_dx, spoke_dy;  // unit vector of each spoke's centre
  std::vector<double> ray_dx, ray_dy;      // of each vessel sub-ray (azimuths × rays_per_azimuth)
};
template <class Table, class Key, class Make>
std::shared_ptr<const Table> shared_table(const Key& key, Make&& make) {
  static std::mutex mutex;
  static std::map<Key, std::weak_ptr<const Table>> tables;
  const std::lock_guard lock(mutex);
  std::weak_ptr<const Table>& slot = tables[key];
  if (auto table = slot.lock()) return table;
  auto table = std::make_shared<const Table>(make());
  slot = table;
  return table;
}

}  // namespace

struct RadarVideo::Impl {
  int k_main = 0, k_side = 0, pulse_cells = 1;
  CountKernel count_kernel = best_count_kernel();  // the receiver's per-cell loops
  std::vector<float> pattern;                      // two-way, per spoke offset
  std::vector<float> range_m;                      // cell centre
  std::vector<float> stc_gain;                     // linear
  std::vector<float> sea_mean;  // sea clutter power over noise per cell, before wind factor
  std::shared_ptr<const DeviateTables> deviates;
  // Sea clutter's K shape per cell and look (sea_texture.h), spikes that last (sea_spikes.h).
  std::unique_ptr<SeaTexture> sea_texture;
  std::unique_ptr<SeaSpikes> sea_spikes;
  double snr_constant = 0;   // C/N: snr = snr_constant·σ/R⁴
  double footprint_rad = 0;  // equivalent two-way beam width Σ pattern·Δφ
  double earth_m = 0, horizon_m = 0, horizon_e = 0;
  int over_land = -1;  // −1 unknown
  // Static cache. Echo power over noise per spoke and cell, beam and pulse applied, as bfloat16
  // (the upper half of a float: 8 mantissa bits, 0.03 dB), and only the runs of cells that
  // echo: most cells of a revolution are open water (about 80 % on the Chesapeake chart), so a
  // revolution streams a fifth of the memory.
  std::vector<StaticRun> static_runs;
  std::vector<RunSpan> static_spans;  // per spoke, into static_runs
  std::vector<std::uint16_t> static_values;
  std::vector<float> land_e;  // elevation of the land top per cell: what a vessel hides behind it
  std::uint32_t land_rise_end = 0;  // land_e rises strictly over cells [0, land_rise_end)
  std::vector<float> sea_e;         // elevation of the sea surface per cell
  std::vector<std::uint32_t> obst_begin, sea_begin;  // CSR per spoke into obstacles, sea_runs
  std::vector<Obstacle> obstacles;
  std::vector<Run> sea_runs;
  std::vector<Mirror> mirrors;
  // Scratch.
  std::vector<RayHit> hits;
  std::vector<std::vector<RayHit>> static_hits;  // per spoke, while the static cache is built
  std::vector<float> buf, sea, zeros;
  std::vector<float> ray_dx, ray_dy, ray_m;
  // Per spoke: how far the farthest vessel whose bounding circle reaches into it lies (its far
  // edge); the vessel rays of the spoke need go no farther.
  std::vector<double> vessel_far_m;
  std::vector<std::vector<RayHit>> ray_hits;
  std::vector<RawHit> raw;
  std::vector<VesselEcho> echoes;
  std::vector<Occluder> occluders;
  std::vector<std::uint32_t> occluder_begin;
  std::vector<SideEcho> strong;
  std::vector<float> side_a, side_b;
  std::vector<std::uint64_t> side_a_blocks, side_b_blocks;
  std::vector<std::uint32_t> echo_begin;
  std::vector<std::uint32_t> echo_reach;  // per window spoke: 1 + the largest reach of its echoes
  std::vector<double> heading_cos, heading_sin;  // per vessel
  std::vector<float> pattern_envelope;  // max of the pattern at this spoke offset or beyond
  std::shared_ptr<const SpokeDirections> directions;
  std::vector<float> wind_factor;  // sea clutter per spoke: ~ +3 dB upwind, −3 dB downwind
  std::vector<float> land_gain;  // per cell: land clutter over noise per unit texture (C·σ0·A/R⁴)
  std::vector<float> rain_volume;  // per cell: rain clutter over noise per unit η (C·V/R⁴)
  std::vector<float> rain_eta, rain_att_db_per_cell;  // per rain cell
  std::vector<InterfererView> interferer_views;       // per interferer, for the antenna position

  // A ship radar that moved less than the reuse distance since its static cache was traced
  // keeps the cache: spoke s's static echoes, sea runs, obstacles and mirror move in range by
  // the part of the displacement along the spoke, rounded to whole cells (shift_cells[s], the
  // same in metres in shift_m[s]); `shifted` is false while the antenna is where it was traced.
  bool shifted = false;
  std::vector<std::int32_t> shift_cells;
  std::vector<float> shift_m;

  float static_max_e(std::uint32_t s, float d) const {
    const Obstacle* b = obstacles.data() + obst_begin[s];
    const Obstacle* e = obstacles.data() + obst_begin[s + 1];
    const Obstacle* it =
        std::lower_bound(b, e, d, [](const Obstacle& o, float v) { return o.range_m < v; });
    return it == b ? kNegInf : (it - 1)->max_e;
  }
  // The same seen from where the antenna is now.
  float seen_max_e(std::uint32_t s, float d) const {
    return static_max_e(s, shifted ? d - shift_m[s] : d);
  }
  // Range of spoke s's first smooth wall from where the antenna is now; ≤ 0: none.
  float mirror_range_m(std::uint32_t s) const {
    const float r = mirrors[s].range_m;
    return shifted && r > 0 ? r + shift_m[s] : r;
  }
  // Sea run k of spoke s from where the antenna is now (cells clipped to the spoke; a run from
  // the antenna or to the end of the spoke keeps that end).
  Run sea_run(std::uint32_t s, std::uint32_t k, std::uint32_t cell_count) const {
    const Run r = sea_runs[k];
    if (!shifted) return r;
    const auto move = [&](std::uint32_t c) {
      return static_cast<std::uint32_t>(std::clamp<std::int64_t>(
          static_cast<std::int64_t>(c) + shift_cells[s], 0, static_cast<std::int64_t>(cell_count)));
    };
    return {r.c0 == 0 ? 0 : move(r.c0), r.c1 == cell_count ? cell_count : move(r.c1)};
  }
};

RadarVideo::RadarVideo(const RadarParameters& p, std::shared_ptr<const StaticScene> world,
                       std::shared_ptr<const VesselScene> vessels, const RadarEffects& effects,
                       std::uint64_t seed)
    : p_(p),
      effects_(effects),
      seed_(seed),
      world_(std::move(world)),
      vessels_(std::move(vessels)),
      impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.k_main = main_lobe_half_width_spokes(p_);
  m.k_side = effects_.side_lobes ? side_lobe_half_width_spokes(p_) : m.k_main;
  m.pattern = pattern_table(p_, m.k_side);
  m.pattern_envelope = m.pattern;
  for (std::size_t k = m.pattern.size() - 1; k-- > 0;)
    m.pattern_envelope[k] = std::max(m.pattern_envelope[k], m.pattern_envelope[k + 1]);
  m.footprint_rad = footprint_rad(m.pattern, p_.azimuths);
  const double cell = p_.cell_size_m();
  m.pulse_cells = std::max(1, static_cast<int>(std::lround(p_.range_resolution_m() / cell)));
  m.snr_constant = radar_equation_constant(p_) / p_.noise_power_w();
  m.earth_m = p_.effective_earth_radius_m();
  m.horizon_m = horizon_distance_m(p_.antenna_height_m, m.earth_m);
  m.horizon_e = horizon_elevation_rad(p_.antenna_height_m, m.earth_m);
  const auto n = static_cast<std::size_t>(p_.range_cells);
  m.range_m.resize(n);
  m.stc_gain.resize(n);
  m.sea_mean.assign(n, 0.0f);
  m.buf.resize(n);
  m.sea.resize(n);
  m.zeros.assign(n, 0.0f);
  for (std::size_t c = 0; c < n; ++c) {
    const double r = (static_cast<double>(c) + 0.5) * cell;
    m.range_m[c] = static_cast<float>(r);
    double stc_db = 0.0;
    if (p_.stc_depth_db > 0 && r < p_.stc_range_m) {
      stc_db = std::min(p_.stc_depth_db, 40.0 * std::log10(p_.stc_range_m / r));
    }
    m.stc_gain[c] = static_cast<float>(std::pow(10.0, -stc_db / 10.0));
  }
  build_directions();
  m.land_gain.resize(n);
  const double land_sigma0 = std::pow(10.0, effects_.land_backscatter_db / 10.0);
  for (std::size_t c = 0; c < n; ++c) {
    const double r = m.range_m[c];
    m.land_gain[c] = static_cast<float>(m.snr_constant * land_sigma0 * r * m.footprint_rad *
                                        std::max(cell, p_.range_resolution_m()) / (r * r * r * r));
  }
  m.rain_volume.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const double r = m.range_m[c];
    m.rain_volume[c] =
        static_cast<float>(m.snr_constant * m.footprint_rad * p_.vertical_beam_rad() *
                           std::max(cell, p_.range_resolution_m()) / (r * r));
  }
  m.sea_texture = std::make_unique<SeaTexture>(p_, m.footprint_rad, seed_);
  m.sea_spikes = std::make_unique<SeaSpikes>(p_, m.pattern, m.k_main, m.footprint_rad, seed_);
  build_weather_tables();
  for (const Interferer& f :
       effects_.interferers) {  // their level and pattern; bearings with the cache
    InterfererView v;
    v.level = std::pow(10.0, f.level_db / 10.0);
    v.bins_per_rad = static_cast<double>(kInterfererPatternBins) / kPi;
    v.their_pattern.resize(kInterfererPatternBins + 1);
    for (std::size_t i = 0; i <= kInterfererPatternBins; ++i) {
      v.their_pattern[i] = static_cast<float>(
          std::sqrt(two_way_pattern(static_cast<double>(i) / v.bins_per_rad,
                                    core::deg_to_rad(f.beam_deg), p_.side_lobe_level_db)));
    }
    m.interferer_views.push_back(std::move(v));
  }
  // Tables of unit-mean deviates: exponential (Rayleigh amplitude: noise) and a spiky compound
  // (exponential speckle × gamma texture of shape ν = kRainClutterShape: the rain's clutter),
  // drawn once for all radars from a fixed stream; the seed picks where each spoke reads them.
  const std::size_t table_size = std::max<std::size_t>(kTableSize, 4 * n);  // spokes read slices
  m.deviates = shared_table<DeviateTables>(table_size, [&] {
    core::RandomStream rs(0x52414441ull, "radar.tables");
    DeviateTables t;
    t.noise.resize(table_size);
    t.speckle.resize(table_size);
    for (std::size_t i = 0; i < table_size; ++i) {
      const double e1 = -std::log(1.0 - rs.uniform());
      t.noise[i] = static_cast<float>(e1);
      t.speckle[i] = static_cast<float>(e1 * sea_clutter_texture(rs.uniform(), rs.uniform()));
    }
    return t;
  });
}

RadarVideo::~RadarVideo() = default;

void RadarVideo::build_weather_tables() {
  Impl& m = *impl_;
  const double cell = p_.cell_size_m();
  const auto n = static_cast<std::size_t>(p_.range_cells);
  m.sea_mean.assign(n, 0.0f);
  for (std::size_t c = 0; c < n && effects_.sea_clutter; ++c) {
    const double r = (static_cast<double>(c) + 0.5) * cell;
    if (r >= m.horizon_m) break;
    const double psi = sea_grazing_rad(r, p_.antenna_height_m, m.earth_m);
    if (psi > 0) {
      const double sigma = sea_clutter_sigma0(effects_.sea_state, psi, p_) *
                           sea_clutter_patch_m2(r, m.footprint_rad, p_);
      m.sea_mean[c] = static_cast<float>(m.snr_constant * sigma / (r * r * r * r));
    }
  }
  const auto azimuth_count = static_cast<std::size_t>(p_.azimuths);
  const double dphi = 2.0 * kPi / p_.azimuths;
  m.wind_factor.resize(azimuth_count);
  for (std::size_t s = 0; s < azimuth_count; ++s) {
    const double az =
        (static_cast<double>(s) + 0.5) * dphi + north_built_rad_;  // grid, as upwind_deg
    m.wind_factor[s] = static_cast<float>(
        std::pow(10.0, 0.3 * std::cos(az - core::deg_to_rad(effects_.upwind_deg))));
  }
  // The swell taken to come with the wind (its direction sets the K shape, sea_texture.h).
  m.sea_texture->set_swell(effects_.upwind_deg, north_built_rad_);
  m.sea_spikes->set_weather(effects_.sea_clutter ? effects_.sea_state : 0.0, m.sea_mean);
  m.rain_eta.clear();
  m.rain_att_db_per_cell.clear();
  for (const RainCell& rc : effects_.rain) {
    m.rain_eta.push_back(static_cast<float>(rain_reflectivity_per_m(rc.rate_mm_h, p_)));
    m.rain_att_db_per_cell.push_back(
        static_cast<float>(2.0 * rain_attenuation_db_per_km(rc.rate_mm_h, p_) * cell / 1000.0));
  }
}

void RadarVideo::build_directions() {
  const auto azimuth_count = static_cast<std::size_t>(p_.azimuths);
  const auto n_sub = static_cast<std::size_t>(p_.rays_per_azimuth);
  const double dphi = 2.0 * kPi / p_.azimuths, north = north_built_rad_;
  // Spoke s is centred on the true azimuth (s + ½)·Δφ: grid azimuth (s + ½)·Δφ + γ.
  impl_->directions = shared_table<SpokeDirections>(std::tuple{azimuth_count, n_sub, north}, [&] {
    SpokeDirections d;
    d.spoke_dx.resize(azimuth_count);
    d.spoke_dy.resize(azimuth_count);
    d.ray_dx.resize(azimuth_count * n_sub);
    d.ray_dy.resize(azimuth_count * n_sub);
    for (std::size_t s = 0; s < azimuth_count; ++s) {
      const double az = (static_cast<double>(s) + 0.5) * dphi + north;
      d.spoke_dx[s] = std::sin(az);
      d.spoke_dy[s] = std::cos(az);
      for (std::size_t j = 0; j < n_sub; ++j) {
        const double ray_az =
            (static_cast<double>(s) + (static_cast<double>(j) + 0.5) / static_cast<double>(n_sub)) *
                dphi +
            north;
        d.ray_dx[s * n_sub + j] = std::sin(ray_az);
        d.ray_dy[s * n_sub + j] = std::cos(ray_az);
      }
    }
    return d;
  });
}

void RadarVideo::set_weather(double sea_state, double upwind_deg, std::vector<RainCell> rain) {
  effects_.sea_state = sea_state;
  effects_.upwind_deg = upwind_deg;
  effects_.rain = std::move(rain);
  build_weather_tables();
}

void RadarVideo::set_antenna(double x_m, double y_m, int own_vessel, double true_north_grid_rad) {
  x_m_ = x_m;
  y_m_ = y_m;
  own_vessel_ = own_vessel;
  north_rad_ = true_north_grid_rad;
}

bool RadarVideo::antenna_over_land() {
  if (impl_->over_land < 0 || std::hypot(x_m_ - cache_x_m_, y_m_ - cache_y_m_) > 0.0) {
    const Surface here = world_->surface_at(x_m_, y_m_);
    if (here != Surface::kUnknown) {
      impl_->over_land = here == Surface::kLand ? 1 : 0;
      return impl_->over_land == 1;
    }
    // Near a coast: parity of land edges to infinity, majority of three rays (one may pass
    // through a vertex).
    std::vector<RayHit> hits;
    int votes = 0;
    for (const double az : {0.0123, 2.1234, 4.2345}) {
      world_->hits(x_m_, y_m_, az, 1e7, hits);
      int land = 0;
      for (const auto& h : hits) land += world_->world().walls[h.primitive].kind == WallKind::kLand;
      votes += land % 2;
    }
    impl_->over_land = votes >= 2 ? 1 : 0;
  }
  return impl_->over_land == 1;
}

double RadarVideo::snr_db(double rcs_m2, double range_m) const {
  return 10.0 * std::log10(impl_->snr_constant * rcs_m2 / std::pow(range_m, 4));
}

int RadarVideo::counts_for(double snr_db_value, double range_m) const {
  const double cell = p_.cell_size_m();
  const auto c =
      std::min<std::size_t>(static_cast<std::size_t>(range_m / cell), impl_->stc_gain.size() - 1);
  const double db = snr_db_value + 10.0 * std::log10(impl_->stc_gain[c]) + p_.gain_db;
  const int max_count = (1 << p_.video_bits) - 1;
  return std::clamp(static_cast<int>(db * p_.counts_per_db()), 0, max_count);
}

// ---------------------------------------------------------------------------------------------
// The static cache, in stages: the constants and an empty cache, the point targets by spoke,
// the interferers' bearings, the first tries of all rays, then spoke by spoke its ray (walls,
// land and sea between them, point targets); each row goes into the cache once no later ray
// reaches it.

namespace {

// An aid to navigation or other small object: a point target, taken spoke by spoke after that
// spoke's ray (it is shadowed by the static world along it).
struct StaticAid {
  std::uint32_t spoke;
  std::uint32_t index;
  double range_m;
};

}  // namespace

// What the stages of one static cache build share.
struct RadarVideo::StaticBuild {
  const RadarWorld& world;
  std::uint32_t azimuth_count, cell_count;
  double dphi, cell, ha, max_range;
  double horizon_all;  // horizon of the highest land
  LandTexture texture;
  std::uint32_t sea_cells;   // cells up to the sea horizon
  std::uint32_t land_cells;  // land clutter only up to the horizon of the highest land
  double wall_gamma, lambda;
  bool start_on_land;
  StaticRows rows;
  std::vector<std::uint16_t> row16;
  float side_peak;
  std::vector<StaticAid> aids;  // by spoke
  std::size_t next_aid;
  std::vector<Surface> ray_surface;  // where each spoke's first ray ends
};

// One spoke's ray through the static world: where it points and what it has passed so far.
struct RadarVideo::StaticRay {
  double dx, dy;
  bool land;
  float max_e;              // highest elevation of the occluders passed
  double last_d;            // range of the last hit
  std::uint32_t sea_start;  // first cell of a run of visible sea still open, or UINT32_MAX
  float* row;
  std::uint32_t spoke;
};

void RadarVideo::build_static_cache() {
  StaticBuild b = start_static_build();
  list_point_targets(b);
  locate_interferers(b);
  trace_first_rays(b);
  for (std::uint32_t s = 0; s < b.azimuth_count; ++s) trace_static_spoke(b, s);
  b.rows.finish([&](std::uint32_t t, const float* row) { finish_static_row(b, t, row); });

  cache_x_m_ = x_m_;
  cache_y_m_ = y_m_;
  ++counters_.static_cache_builds;
}

RadarVideo::StaticBuild RadarVideo::start_static_build() {
  Impl& m = *impl_;
  const RadarWorld& world = world_->world();
  const auto azimuth_count = static_cast<std::uint32_t>(p_.azimuths);
  const auto cell_count = static_cast<std::uint32_t>(p_.range_cells);
  const double dphi = 2.0 * kPi / azimuth_count, cell = p_.cell_size_m(), ha = p_.antenna_height_m;
  const double max_range = p_.max_range_m;
  const double horizon_all = radar_horizon_m(ha, world.max_height_m, m.earth_m);
  const auto sea_cells = static_cast<std::uint32_t>(
      std::lower_bound(m.range_m.begin(), m.range_m.end(), static_cast<float>(m.horizon_m)) -
      m.range_m.begin());
  const auto land_cells = static_cast<std::uint32_t>(
      std::lower_bound(m.range_m.begin(), m.range_m.end(), static_cast<float>(horizon_all)) -
      m.range_m.begin());
  const double wall_gamma = std::pow(10.0, effects_.wall_backscatter_db / 10.0);
  const double lambda = p_.wavelength_m();
  const bool start_on_land = antenna_over_land();
  StaticBuild b{world,
                azimuth_count,
                cell_count,
                dphi,
                cell,
                ha,
                max_range,
                horizon_all,
                LandTexture(),
                sea_cells,
                land_cells,
                wall_gamma,
                lambda,
                start_on_land,
                StaticRows(azimuth_count, cell_count, static_cast<std::uint32_t>(m.k_side)),
                std::vector<std::uint16_t>(cell_count),
                0.0f,
                {},
                0,
                {}};
  // Each finished row, rounded to bfloat16, goes into the cache as its runs (finish_static_row).
  const std::size_t values_before = m.static_values.size();
  m.static_runs.clear();
  m.static_values.clear();
  m.static_values.reserve(std::max<std::size_t>(
      values_before, static_cast<std::size_t>(azimuth_count) * cell_count / 4));
  m.static_spans.assign(azimuth_count, RunSpan{});
  m.land_e.resize(cell_count);
  m.sea_e.resize(cell_count);
  for (std::uint32_t c = 0; c < cell_count; ++c)
    m.sea_e[c] = static_cast<float>(elevation_rad(0.0, ha, m.range_m[c], m.earth_m));
  for (std::uint32_t c = 0; c < cell_count; ++c)
    m.land_e[c] =
        static_cast<float>(elevation_rad(world.land_height_m, ha, m.range_m[c], m.earth_m));
  m.land_rise_end = cell_count == 0 ? 0 : 1;
  while (m.land_rise_end < cell_count && m.land_e[m.land_rise_end] > m.land_e[m.land_rise_end - 1])
    ++m.land_rise_end;
  b.side_peak = m.pattern[static_cast<std::size_t>(std::min(m.k_main + 1, m.k_side))];
  m.obst_begin.assign(1, 0);
  m.sea_begin.assign(1, 0);
  m.obstacles.clear();
  m.sea_runs.clear();
  m.mirrors.assign(azimuth_count, Mirror{});
  return b;
}

// Aids to navigation and other small objects in range, by spoke.
void RadarVideo::list_point_targets(StaticBuild& b) {
  const std::uint32_t azimuth_count = b.azimuth_count;
  for (std::size_t i = 0; i < b.world.points.size(); ++i) {
    const PointObject& o = b.world.points[i];
    const double ex = o.x_m - x_m_, ey = o.y_m - y_m_, d = std::hypot(ex, ey);
    if (d < 1.0 || d >= b.max_range) continue;
    const double az = core::wrap_two_pi(std::atan2(ex, ey) - north_built_rad_);
    b.aids.push_back({std::min(azimuth_count - 1, static_cast<std::uint32_t>(az / b.dphi)),
                      static_cast<std::uint32_t>(i), d});
  }
  std::stable_sort(b.aids.begin(), b.aids.end(),
                   [](const StaticAid& x, const StaticAid& y) { return x.spoke < y.spoke; });
  b.next_aid = 0;
}

// The interferers' bearings from here and our one-way gain towards them per spoke.
void RadarVideo::locate_interferers(const StaticBuild& b) {
  Impl& m = *impl_;
  const std::uint32_t azimuth_count = b.azimuth_count;
  const double dphi = b.dphi;
  for (std::size_t q = 0; q < effects_.interferers.size(); ++q) {
    const Interferer& f = effects_.interferers[q];
    InterfererView& v = m.interferer_views[q];
    const double to_them = std::atan2(f.x_m - x_m_, f.y_m - y_m_);
    v.to_us_rad = to_them + kPi;
    v.our_gain.resize(azimuth_count);
    for (std::uint32_t s = 0; s < azimuth_count; ++s) {
      v.our_gain[s] = static_cast<float>(
          std::sqrt(two_way_pattern(core::wrap_pi((s + 0.5) * dphi + north_built_rad_ - to_them),
                                    p_.horizontal_beam_rad(), p_.side_lobe_level_db)));
    }
  }
}

// Land/water state along a ray comes from the parity of land edges crossed. A ray through a
// vertex can miscount, so the parity is checked: against the land raster where the ray ends
// (at max_range) in a cell no coast passes through, else against infinity (open water).
// A ray that fails is nudged a little within the spoke (retrace_until_parity_holds).
inline Surface RadarVideo::static_ray_end(const StaticBuild& b, double az, float& trace_m) const {
  const double max_range = b.max_range;
  const Surface end =
      world_->surface_at(x_m_ + max_range * std::sin(az), y_m_ + max_range * std::cos(az));
  trace_m = end == Surface::kUnknown ? 1e7f : static_cast<float>(max_range);
  return end;
}

inline bool RadarVideo::static_parity_ok(const StaticBuild& b, const std::vector<RayHit>& hits,
                                         Surface end) const {
  int crossings = 0;
  for (const RayHit& h : hits) crossings += b.world.walls[h.primitive].kind == WallKind::kLand;
  const bool flips = crossings % 2 == 1;
  const bool start_on_land = b.start_on_land;
  return end == Surface::kUnknown ? flips == start_on_land
                                  : (start_on_land != flips) == (end == Surface::kLand);
}

// First tries of all spokes in packets of 16 rays.
void RadarVideo::trace_first_rays(StaticBuild& b) {
  Impl& m = *impl_;
  const std::uint32_t azimuth_count = b.azimuth_count;
  std::vector<float> ray_x(azimuth_count), ray_y(azimuth_count), ray_m(azimuth_count);
  b.ray_surface.resize(azimuth_count);
  for (std::uint32_t s = 0; s < azimuth_count; ++s) {
    ray_x[s] = static_cast<float>(m.directions->spoke_dx[s]);
    ray_y[s] = static_cast<float>(m.directions->spoke_dy[s]);
    b.ray_surface[s] = static_ray_end(b, (s + 0.5) * b.dphi + north_built_rad_, ray_m[s]);
  }
  m.static_hits.resize(azimuth_count);
  world_->hits_from(x_m_, y_m_, ray_x.data(), ray_y.data(), ray_m.data(), azimuth_count,
                    m.static_hits.data());
}

// Spoke s: its ray's walls and the land and sea between them, then its point targets.
void RadarVideo::trace_static_spoke(StaticBuild& b, std::uint32_t s) {
  Impl& m = *impl_;
  const double az = retrace_until_parity_holds(b, s);
  while (!m.hits.empty() && m.hits.back().range_m > b.max_range) m.hits.pop_back();
  StaticRay ray{std::sin(az), std::cos(az), b.start_on_land, kNegInf, 0.0, UINT32_MAX, nullptr, s};
  b.rows.begin_ray(s);
  ray.row = b.rows.row(s);
  for (const RayHit& h : m.hits) {
    if (!static_wall_hit(b, ray, s, h)) break;
  }
  if (ray.last_d < b.max_range) static_interval(b, ray, ray.last_d, b.max_range);
  if (ray.sea_start != UINT32_MAX) m.sea_runs.push_back({ray.sea_start, b.cell_count});
  m.obst_begin.push_back(static_cast<std::uint32_t>(m.obstacles.size()));
  m.sea_begin.push_back(static_cast<std::uint32_t>(m.sea_runs.size()));
  add_point_targets(b, s);
  b.rows.end_ray(s, [&](std::uint32_t t, const float* row) { finish_static_row(b, t, row); });
}

// The hits of spoke s's ray into m.hits (the first try, else nudged tries); its azimuth.
inline double RadarVideo::retrace_until_parity_holds(StaticBuild& b, std::uint32_t s) {
  Impl& m = *impl_;
  double az = (s + 0.5) * b.dphi + north_built_rad_;
  m.hits.swap(m.static_hits[s]);
  Surface end = b.ray_surface[s];
  for (int attempt = 1; attempt < 4 && !static_parity_ok(b, m.hits, end); ++attempt) {
    ++counters_.parity_retries;
    az = (s + 0.5 + 0.11 * attempt) * b.dphi + north_built_rad_;
    float trace_m = 0;
    end = static_ray_end(b, az, trace_m);
    world_->hits(x_m_, y_m_, az, trace_m, m.hits);
  }
  return az;
}

// A wall on the ray: the land or sea before it, its echo (and mirror), its shadow. False once
// the ray has passed the horizon of the highest land.
inline bool RadarVideo::static_wall_hit(StaticBuild& b, StaticRay& ray, std::uint32_t s,
                                        const RayHit& h) {
  Impl& m = *impl_;
  const Wall& w = b.world.walls[h.primitive];
  const double d = h.range_m;
  const double ha = b.ha;
  static_interval(b, ray, ray.last_d, d);
  if (ray.sea_start != UINT32_MAX) {
    m.sea_runs.push_back(
        {ray.sea_start, static_cast<std::uint32_t>(std::min<double>(b.cell_count, d / b.cell))});
    ray.sea_start = UINT32_MAX;
  }
  ray.last_d = d;
  const double e_t = elevation_rad(w.top_m, ha, d, m.earth_m);
  const double e_b = elevation_rad(0.0, ha, d, m.earth_m);
  const double low = std::max<double>(ray.max_e, d > m.horizon_m ? m.horizon_e : e_b);
  const double frac = std::clamp((e_t - low) / (e_t - e_b), 0.0, 1.0);
  if (w.reflective && frac > 0.0) {
    const double cos_i = incidence_cos(ray.dx, ray.dy, w.x1_m - w.x0_m, w.y1_m - w.y0_m);
    const double width = d * b.dphi, height = w.top_m * frac;
    double sigma = b.wall_gamma * width * height * cos_i;
    if (w.smooth) {
      // Flat plate 4π·A²/λ², narrowed to the specular direction by the plate's width.
      const double lambda = b.lambda;
      const double plate = width * height, lobe = lambda / std::max(width, lambda);
      const double off = std::acos(std::min(1.0, cos_i));
      sigma +=
          4.0 * kPi * plate * plate / (lambda * lambda) * std::exp(-(off * off) / (lobe * lobe));
      if (m.mirrors[s].range_m < 0) m.mirrors[s] = {static_cast<float>(d), h.primitive};
    }
    spread_point_echo(b, s, static_cast<float>(d),
                      static_cast<float>(m.snr_constant * sigma / (d * d * d * d)));
  }
  if (w.occludes && e_t > ray.max_e) {
    ray.max_e = static_cast<float>(e_t);
    m.obstacles.push_back({static_cast<float>(d), ray.max_e});
  }
  if (w.kind == WallKind::kLand) ray.land = !ray.land;
  return !(d > b.horizon_all);
}

// Land surface or open sea between two hits.
inline void RadarVideo::static_interval(StaticBuild& b, StaticRay& ray, double d0, double d1) {
  Impl& m = *impl_;
  const std::uint32_t cell_count = b.cell_count;
  const double cell = b.cell;
  float* row = ray.row;
  const auto c0 =
      static_cast<std::uint32_t>(std::min<double>(cell_count, std::ceil(d0 / cell - 0.5)));
  const auto c1 =
      static_cast<std::uint32_t>(std::min<double>(cell_count, std::ceil(d1 / cell - 0.5)));
  if (ray.land) {  // land seen above everything nearer: clutter (texture × per-range gain)
    float max_e = ray.max_e;
    std::uint32_t from = c0;
#ifdef VW_LAND_AVX2
    // Where land_e rises strictly, the cells above max_e are a suffix and each one raises it:
    // no running maximum needed, four cells at a time.
    const std::uint32_t rise_end = std::min({c1, b.land_cells, m.land_rise_end});
    const double reach = std::max(std::fabs(x_m_), std::fabs(y_m_)) + b.max_range;
    if (m.count_kernel != CountKernel::kPlain && c0 < rise_end && reach < kLandTexture32BitM) {
      const float* first = std::partition_point(m.land_e.data() + c0, m.land_e.data() + rise_end,
                                                [max_e](float v) { return v <= max_e; });
      const auto c_first = static_cast<std::uint32_t>(first - m.land_e.data());
      if (c_first < rise_end) {
        b.rows.mark(ray.spoke, c_first, rise_end);
        land_clutter_avx2(c_first, rise_end, m.range_m.data(), m.land_gain.data(), x_m_, y_m_,
                          ray.dx, ray.dy, b.texture.factor.data(), row);
        max_e = m.land_e[rise_end - 1];
      }
      from = rise_end;
    }
#endif
    std::uint32_t first_written = UINT32_MAX, last_written = 0;
    for (std::uint32_t c = from; c < std::min(c1, b.land_cells); ++c) {
      const float e = m.land_e[c];
      if (e > max_e) {
        const double d = m.range_m[c];
        row[c] += m.land_gain[c] * b.texture(x_m_ + d * ray.dx, y_m_ + d * ray.dy);
        max_e = e;
        first_written = std::min(first_written, c);
        last_written = c;
      }
    }
    if (first_written != UINT32_MAX) b.rows.mark(ray.spoke, first_written, last_written + 1);
    ray.max_e = max_e;
  }
  if (!ray.land) {  // the sea the antenna sees: sea_e rises up to the horizon, so a suffix
    const float max_e = ray.max_e;
    const std::uint32_t sea_end = std::min(c1, b.sea_cells);
    const float* first =
        std::partition_point(m.sea_e.data() + std::min(c0, sea_end), m.sea_e.data() + sea_end,
                             [max_e](float v) { return v <= max_e; });
    const auto start = static_cast<std::uint32_t>(first - m.sea_e.data());
    if (start < sea_end) {
      if (sea_end < c1)
        m.sea_runs.push_back({start, sea_end});
      else
        ray.sea_start = start;  // open: closed at the next hit
    }
  }
  if (ray.land && ray.sea_start != UINT32_MAX) {
    m.sea_runs.push_back({ray.sea_start, c1});
    ray.sea_start = UINT32_MAX;
  }
}

// A point echo through the beam pattern (main lobe; side lobes when strong) and the pulse
// length, as far as the pattern keeps it above 2 % of the noise.
inline void RadarVideo::spread_point_echo(StaticBuild& b, std::uint32_t spoke, double range_m,
                                          float snr) {
  Impl& m = *impl_;
  const std::uint32_t azimuth_count = b.azimuth_count, cell_count = b.cell_count;
  const auto c0 = static_cast<std::uint32_t>(range_m / b.cell + 0.5);  // as a vessel's echo
  if (c0 >= cell_count) return;
  const std::uint32_t c1 = std::min(cell_count, c0 + static_cast<std::uint32_t>(m.pulse_cells));
  const float need = 0.02f / snr;
  const auto reach =
      static_cast<int>(std::partition_point(m.pattern_envelope.begin(), m.pattern_envelope.end(),
                                            [need](float v) { return v >= need; }) -
                       m.pattern_envelope.begin()) -
      1;
  const int k = std::min(reach, snr * b.side_peak > 0.3f ? m.k_side : m.k_main);
  for (int o = -k; o <= k; ++o) {
    const float v = snr * m.pattern[static_cast<std::size_t>(std::abs(o))];
    if (v < 0.02f) continue;
    // (spoke + o) mod azimuths without a division (|o| is below azimuths: one step at most).
    std::int64_t t = static_cast<std::int64_t>(spoke) + o;
    while (t < 0) t += azimuth_count;
    while (t >= static_cast<std::int64_t>(azimuth_count)) t -= azimuth_count;
    b.rows.mark(static_cast<std::uint32_t>(t), c0, c1);
    float* row = b.rows.row(static_cast<std::uint32_t>(t));
    for (std::uint32_t c = c0; c < c1; ++c) row[c] += v;
  }
}

// The point targets of spoke s, as far as the static world along its ray lets them show.
inline void RadarVideo::add_point_targets(StaticBuild& b, std::uint32_t s) {
  Impl& m = *impl_;
  const double ha = b.ha;
  for (; b.next_aid < b.aids.size() && b.aids[b.next_aid].spoke == s; ++b.next_aid) {
    const StaticAid& aid = b.aids[b.next_aid];
    const PointObject& o = b.world.points[aid.index];
    const double d = aid.range_m;
    const double e_t = elevation_rad(o.height_m, ha, d, m.earth_m);
    const double e_b = elevation_rad(0.0, ha, d, m.earth_m);
    const double low = std::max<double>(m.static_max_e(s, static_cast<float>(d)),
                                        d > m.horizon_m ? m.horizon_e : e_b);
    const double frac = std::clamp((e_t - low) / (e_t - e_b), 0.0, 1.0);
    if (frac > 0.0)
      spread_point_echo(b, s, static_cast<float>(d),
                        static_cast<float>(m.snr_constant * o.rcs_m2 * frac / (d * d * d * d)));
  }
}

// A finished row, rounded to bfloat16, into the cache as its runs.
inline void RadarVideo::finish_static_row(StaticBuild& b, std::uint32_t t, const float* row) {
  Impl& m = *impl_;
  m.static_spans[t].begin = static_cast<std::uint32_t>(m.static_runs.size());
  b.rows.written(t, [&](std::uint32_t c0, std::uint32_t c1) {
    to_bfloat16(c1 - c0, row + c0, b.row16.data() + c0);
    append_runs(b.row16.data(), c0, c1, m.static_runs, m.static_values);
  });
  m.static_spans[t].end = static_cast<std::uint32_t>(m.static_runs.size());
}

// ---------------------------------------------------------------------------------------------
// Rendering, in stages. 1. Vessels, over the rendered spokes plus the side-lobe reach either
// side (the window): which spokes need rays, the rays, the visible vessel parts and ghosts on
// each, their echoes per spoke, the strong ones grouped for the side lobes. 2. Each spoke:
// static echoes, vessel shadows and echoes, side lobes, rain, sea clutter, interference, the
// receiver.

namespace {

// Side lobes of strong echoes: the echoes of 8 neighbouring spokes (0.7°, less than a lobe)
// in one cell are spread together from their middle spoke. Groups are aligned to absolute
// spoke numbers, so the video does not depend on how the steps cut the revolution.
constexpr std::int64_t kGroup = 8;
// Side lobes vary slowly with the offset: they are summed at every kSideStep-th spoke
// (absolute numbering) and interpolated linearly in between.
constexpr std::int64_t kSideStep = 4;

inline std::int64_t group_of(const SideEcho& e, std::int64_t group_phase) {
  return (e.spoke + group_phase) / kGroup;
}

// How far in azimuth an echo still shows: the farthest offset where the pattern (its upper
// envelope) keeps it above 5 % of the noise power.
inline std::uint32_t reach_of(const std::vector<float>& pattern_envelope, float snr) {
  const float need = 0.05f / snr;
  const auto it = std::partition_point(pattern_envelope.begin(), pattern_envelope.end(),
                                       [need](float v) { return v >= need; });
  return static_cast<std::uint32_t>(it - pattern_envelope.begin()) - 1;  // pattern[0] = 1 ≥ need
}
// min(reach_of(…), limit), searching offsets 0…limit only (the envelope does not rise).
inline std::uint32_t reach_within(const std::vector<float>& pattern_envelope, float snr,
                                  std::uint32_t limit) {
  const float need = 0.05f / snr;
  if (limit + 1 >= pattern_envelope.size()) return std::min(reach_of(pattern_envelope, snr), limit);
  if (pattern_envelope[limit] >= need) return limit;
  const auto it =
      std::partition_point(pattern_envelope.begin(), pattern_envelope.begin() + limit + 1,
                           [need](float v) { return v >= need; });
  return static_cast<std::uint32_t>(it - pattern_envelope.begin()) - 1;
}

}  // namespace

// A sample row of the side lobes of strong echoes (add_side_lobes interpolates between two).
// The blocks of kSideBlock cells it wrote are marked: strong echoes are a few pulses per row,
// and cells that are zero in both rows need not be visited.
constexpr std::uint32_t kSideBlock = 16;
struct RadarVideo::SideRow {
  std::int64_t spoke = std::numeric_limits<std::int64_t>::min();
  std::vector<float>* cells = nullptr;
  std::vector<std::uint64_t>* blocks = nullptr;  // bit b of word b / 64: block b written
};

// What the stages of one render call share.
struct RadarVideo::RenderFrame {
  std::uint32_t azimuth_count, cell_count;
  double dphi, cell, ha, max_range;
  int n_sub;
  double band_rcs;                         // vessel RCS is given at X band
  std::uint32_t window, window_first;      // spokes traced for vessels
  std::vector<std::uint32_t> part_hits;    // sub-rays that see each vessel part (vessel·2 + part)
  std::vector<std::uint8_t> vessel_spoke;  // spokes a vessel's bounding circle reaches into
  std::size_t next_ray;                    // next of the traced vessel rays
  // The current sub-ray's vessel hits, read where trace_vessel_rays left them: a buffer passed
  // along instead would leave most rays' lists without room and allocate them again.
  std::span<const RayHit> hits;
  std::vector<RayHit> ghost_hits;
  std::vector<std::uint32_t> seen;
  float side_peak;
  std::int64_t group_phase, side_phase;
  SideRow side_a, side_b;
  int max_count, ftc_cells;
  float cpdb, gain_db;
  std::vector<float> rain_att, rain_clutter, logv;
};

// Rain along one spoke: the cells [c0, c1) it covers, the attenuation it reached behind them.
struct RadarVideo::SpokeRain {
  bool any = false;
  std::uint32_t c0, c1;
  float behind = 1.0f;
};

void RadarVideo::render(std::uint32_t first_spoke, std::uint32_t count, std::uint64_t revolution,
                        std::uint8_t* out) {
  count = std::min(count, static_cast<std::uint32_t>(p_.azimuths));
  refresh_static_cache();
  RenderFrame f = open_render_frame(first_spoke, count);
  const double rev = static_cast<double>(revolution), spokes = p_.azimuths;
  const bool wraps = first_spoke + count > f.azimuth_count;  // sea spikes of these spokes' times
  impl_->sea_spikes->prepare(
      x_m_, y_m_, north_built_rad_,
      (rev + (wraps ? 0.0 : first_spoke / spokes)) * p_.rotation_period_s,
      (rev + (wraps ? 1.0 : (first_spoke + count) / spokes)) * p_.rotation_period_s);

  // 1. Vessels.
  mark_vessel_spokes(f);
  trace_vessel_rays(f);
  for (std::uint32_t w = 0; w < f.window; ++w) collect_vessel_hits(f, w);
  form_vessel_echoes(f);
  merge_cell_echoes(f);
  group_strong_echoes(f);

  // 2. Each spoke: echoes, clutter, rain, noise, interference -> log video counts.
  for (std::uint32_t i = 0; i < count; ++i) {
    render_spoke(f, (first_spoke + i) % f.azimuth_count, revolution,
                 out + static_cast<std::size_t>(i) * f.cell_count);
  }
}

double RadarVideo::static_reuse_m() const {
  return std::max(0.5 * p_.cell_size_m(), kStaticReuseResolutions * p_.range_resolution_m());
}

// The static cache is rebuilt when the antenna moved more than static_reuse_m() from where it
// was traced, or when true north turned by a 64th of a spoke (γ along a vessel radar's track:
// some 200 m); until then each spoke's static part is moved in range by the displacement along
// it (docs/radar.md §1, "A ship radar's static cache").
void RadarVideo::refresh_static_cache() {
  Impl& m = *impl_;
  const bool north_turned =
      std::fabs(north_rad_ - north_built_rad_) > 2.0 * kPi / p_.azimuths / 64.0;
  if (north_turned) {
    north_built_rad_ = north_rad_;
    build_directions();
    build_weather_tables();
  }
  const double mx = x_m_ - cache_x_m_, my = y_m_ - cache_y_m_;
  const bool moved = std::hypot(mx, my) > static_reuse_m();
  if (north_turned || moved || m.static_spans.empty()) {
    m.over_land = -1;
    build_static_cache();
    m.shifted = false;
    return;
  }
  m.shifted = mx != 0.0 || my != 0.0;
  if (!m.shifted) return;
  // A static point r along spoke s from where the cache was traced is r − m·u_s from here.
  const auto azimuth_count = static_cast<std::size_t>(p_.azimuths);
  const double cell = p_.cell_size_m();
  m.shift_cells.resize(azimuth_count);
  m.shift_m.resize(azimuth_count);
  for (std::size_t s = 0; s < azimuth_count; ++s) {
    const double along = mx * m.directions->spoke_dx[s] + my * m.directions->spoke_dy[s];
    m.shift_cells[s] = static_cast<std::int32_t>(std::lround(-along / cell));
    m.shift_m[s] = static_cast<float>(m.shift_cells[s] * cell);
  }
}

RadarVideo::RenderFrame RadarVideo::open_render_frame(std::uint32_t first_spoke,
                                                      std::uint32_t count) {
  Impl& m = *impl_;
  const auto azimuth_count = static_cast<std::uint32_t>(p_.azimuths);
  const auto cell_count = static_cast<std::uint32_t>(p_.range_cells);
  const double dphi = 2.0 * kPi / azimuth_count, cell = p_.cell_size_m(), ha = p_.antenna_height_m;
  const int n_sub = p_.rays_per_azimuth;
  const std::uint32_t margin = static_cast<std::uint32_t>(m.k_side);
  const std::uint32_t window = std::min<std::uint32_t>(azimuth_count, count + 2 * margin);
  const std::uint32_t window_first =
      (first_spoke + azimuth_count - (window == azimuth_count ? 0 : margin)) % azimuth_count;
  const int ftc_cells =
      p_.ftc_time_constant_s > 0
          ? std::max(1, static_cast<int>(p_.ftc_time_constant_s * kSpeedOfLightMps / 2 / cell))
          : 0;
  m.raw.clear();
  // Hulls rising above everything nearer, per sub-ray of the window: one list, offsets per sub-ray.
  m.occluders.clear();
  m.occluder_begin.assign(static_cast<std::size_t>(window) * n_sub + 1, 0);
  m.side_a.assign(cell_count, 0.0f);
  m.side_b.assign(cell_count, 0.0f);
  const std::size_t block_words = (cell_count + 64 * kSideBlock - 1) / (64 * kSideBlock);
  m.side_a_blocks.assign(block_words, 0);
  m.side_b_blocks.assign(block_words, 0);
  // Members in declaration order (RenderFrame).
  return RenderFrame{azimuth_count,
                     cell_count,
                     dphi,
                     cell,
                     ha,
                     p_.max_range_m,
                     n_sub,
                     std::sqrt(p_.frequency_hz() / 9.41e9),
                     window,
                     window_first,
                     std::vector<std::uint32_t>(vessels_->vessels().size() * 2, 0),
                     std::vector<std::uint8_t>(azimuth_count, 0),
                     0,
                     {},
                     {},
                     {},
                     m.pattern[static_cast<std::size_t>(std::min(m.k_main + 1, m.k_side))],
                     static_cast<std::int64_t>(window_first) % kGroup,
                     static_cast<std::int64_t>(window_first) % kSideStep,
                     SideRow{std::numeric_limits<std::int64_t>::min(), &m.side_a, &m.side_a_blocks},
                     SideRow{std::numeric_limits<std::int64_t>::min(), &m.side_b, &m.side_b_blocks},
                     (1 << p_.video_bits) - 1,
                     ftc_cells,
                     static_cast<float>(p_.counts_per_db()),
                     static_cast<float>(p_.gain_db),
                     std::vector<float>(cell_count),
                     std::vector<float>(cell_count),
                     std::vector<float>(cell_count)};
}

// Spokes a vessel's bounding circle reaches into: only those need vessel rays.
void RadarVideo::mark_vessel_spokes(RenderFrame& f) {
  Impl& m = *impl_;
  const auto& boxes = vessels_->vessels();
  const std::uint32_t azimuth_count = f.azimuth_count;
  const double dphi = f.dphi;
  std::vector<double>& far_m = m.vessel_far_m;
  far_m.assign(azimuth_count, 0.0);
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    if (static_cast<int>(k) == own_vessel_) continue;
    const VesselBox& b = boxes[k];
    const double ex = b.x_m - x_m_, ey = b.y_m - y_m_, d = std::hypot(ex, ey);
    const double r = 0.5 * std::hypot(b.length_m, b.beam_m) + 1.0;
    if (d - r > f.max_range) continue;
    const double far = d + r + 1.0;  // beyond every point of the hull (1 m for the rounding)
    if (d <= r) {
      std::fill(f.vessel_spoke.begin(), f.vessel_spoke.end(), 1);
      for (double& v : far_m) v = std::max(v, far);
      continue;
    }
    const double az = core::wrap_two_pi(std::atan2(ex, ey) - north_built_rad_),
                 half = std::asin(r / d);
    const auto s0 = static_cast<std::int64_t>(std::floor((az - half) / dphi));
    const auto s1 = static_cast<std::int64_t>(std::floor((az + half) / dphi));
    for (std::int64_t t = s0; t <= s1; ++t) {
      const auto spoke =
          static_cast<std::size_t>((t % azimuth_count + azimuth_count) % azimuth_count);
      f.vessel_spoke[spoke] = 1;
      far_m[spoke] = std::max(far_m[spoke], far);
    }
  }
  m.heading_cos.resize(boxes.size());
  m.heading_sin.resize(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    m.heading_cos[k] = std::cos(boxes[k].heading_rad);
    m.heading_sin[k] = std::sin(boxes[k].heading_rad);
  }
}

// All vessel rays of the window in packets of 16; their hits are taken in spoke order.
void RadarVideo::trace_vessel_rays(RenderFrame& f) {
  Impl& m = *impl_;
  const std::uint32_t azimuth_count = f.azimuth_count;
  const int n_sub = f.n_sub;
  m.ray_dx.clear();
  m.ray_dy.clear();
  m.ray_m.clear();
  for (std::uint32_t w = 0; w < f.window; ++w) {
    const std::uint32_t s = (f.window_first + w) % azimuth_count;
    if (f.vessel_spoke[s] == 0) continue;
    // The hits are the same as up to the full range: no vessel reaches beyond far_m.
    const auto range_m = static_cast<float>(std::min(f.max_range, m.vessel_far_m[s]));
    for (int j = 0; j < n_sub; ++j) {
      m.ray_m.push_back(range_m);
      m.ray_dx.push_back(
          static_cast<float>(m.directions->ray_dx[static_cast<std::size_t>(s) * n_sub + j]));
      m.ray_dy.push_back(
          static_cast<float>(m.directions->ray_dy[static_cast<std::size_t>(s) * n_sub + j]));
    }
  }
  if (m.ray_hits.size() < m.ray_dx.size()) m.ray_hits.resize(m.ray_dx.size());
  vessels_->hits_from(x_m_, y_m_, m.ray_dx.data(), m.ray_dy.data(), m.ray_dx.size(), m.ray_m.data(),
                      own_vessel_, m.ray_hits.data());
  counters_.vessel_rays += m.ray_dx.size();
}

// Window spoke w: on each sub-ray the vessel parts it sees and, off a smooth wall, a ghost.
inline void RadarVideo::collect_vessel_hits(RenderFrame& f, std::uint32_t w) {
  Impl& m = *impl_;
  const std::uint32_t s = (f.window_first + w) % f.azimuth_count;
  const bool traced = f.vessel_spoke[s] != 0;
  const bool mirrored = effects_.multipath && m.mirror_range_m(s) > 0;
  if (!traced && !mirrored) return;
  const int n_sub = f.n_sub;
  for (int j = 0; j < n_sub; ++j) {
    const double dx = m.directions->ray_dx[static_cast<std::size_t>(s) * n_sub + j],
                 dy = m.directions->ray_dy[static_cast<std::size_t>(s) * n_sub + j];
    f.hits = traced ? std::span<const RayHit>(m.ray_hits[f.next_ray++]) : std::span<const RayHit>();
    visible_vessel_parts(f, s, w, j, dx, dy);
    if (mirrored) add_ghost(f, s, w, dx, dy);
  }
}

// The vessel parts sub-ray j of window spoke w hits: the share of each that shows above the
// static world and the hulls in front, and its aspect; the hulls as occluders of what is behind.
inline void RadarVideo::visible_vessel_parts(RenderFrame& f, std::uint32_t s, std::uint32_t w,
                                             int j, double dx, double dy) {
  Impl& m = *impl_;
  const auto& boxes = vessels_->vessels();
  const double ha = f.ha;
  float vmax = kNegInf;
  f.seen.clear();
  const std::size_t sub_ray = static_cast<std::size_t>(w) * f.n_sub + static_cast<std::size_t>(j);
  for (const RayHit& h : f.hits) {
    const std::uint32_t vp = h.primitive / 4;                                   // vessel·2 + part
    if (std::find(f.seen.begin(), f.seen.end(), vp) != f.seen.end()) continue;  // leaving the box
    f.seen.push_back(vp);
    const VesselBox& b = boxes[vp / 2];
    const double d = h.range_m;
    const double height = vp % 2 == 0 ? b.hull_height_m : b.superstructure_height_m;
    const double e_t = elevation_rad(height, ha, d, m.earth_m);
    const double e_b = elevation_rad(0.0, ha, d, m.earth_m);
    const double low =
        std::max<double>({static_cast<double>(m.seen_max_e(s, h.range_m)),
                          static_cast<double>(vmax), d > m.horizon_m ? m.horizon_e : e_b});
    const double frac = std::clamp((e_t - low) / (e_t - e_b), 0.0, 1.0);
    ++f.part_hits[vp];
    if (e_t > vmax) {
      vmax = static_cast<float>(e_t);
      m.occluders.push_back({h.range_m, vmax});
      ++m.occluder_begin[sub_ray + 1];
    }
    // Aspect: a side seen square-on glints (specular), an end-on hull is weaker.
    // cos(az − heading) and, for the sides (heading + 90°), sin(az − heading).
    const double ch = m.heading_cos[vp / 2], sh = m.heading_sin[vp / 2];
    const double cos_i = std::fabs(h.primitive % 2 == 0 ? dx * ch - dy * sh : dy * ch + dx * sh);
    const double c2 = cos_i * cos_i, c4 = c2 * c2;
    const double aspect = 0.4 + 2.4 * c4 * c4;
    if (frac > 0.0)
      m.raw.push_back(
          {w, vp, h.range_m, static_cast<float>(frac), static_cast<float>(aspect), 1.0f});
  }
}

// Multipath: the ray reflected off a smooth wall finds a vessel: a ghost behind the wall.
inline void RadarVideo::add_ghost(RenderFrame& f, std::uint32_t s, std::uint32_t w, double dx,
                                  double dy) {
  Impl& m = *impl_;
  const Mirror& mirror = m.mirrors[s];
  const float mirror_m = m.mirror_range_m(s);
  const Wall& wall = world_->world().walls[mirror.wall];
  const double wx = wall.x1_m - wall.x0_m, wy = wall.y1_m - wall.y0_m, wl = std::hypot(wx, wy);
  const double nx = -wy / wl, ny = wx / wl, dot = dx * nx + dy * ny;
  const double rx = dx - 2 * dot * nx, ry = dy - 2 * dot * ny;
  const double px = x_m_ + mirror_m * dx, py = y_m_ + mirror_m * dy;
  vessels_->hits_along(px, py, rx, ry, f.max_range - mirror_m, own_vessel_, f.ghost_hits);
  ++counters_.vessel_rays;
  if (!f.ghost_hits.empty()) {
    const RayHit& g = f.ghost_hits.front();
    const double total = mirror_m + g.range_m;
    m.raw.push_back(
        {w, g.primitive / 4, static_cast<float>(total), 1.0f, 1.0f,
         static_cast<float>(effects_.mirror_reflectivity * effects_.mirror_reflectivity)});
    ++counters_.ghost_echoes;
  }
}

// Echoes per spoke of the window (raw is in window order): one list, offsets per spoke.
void RadarVideo::form_vessel_echoes(RenderFrame& f) {
  Impl& m = *impl_;
  const auto& boxes = vessels_->vessels();
  std::vector<std::uint32_t>& occ_begin = m.occluder_begin;
  for (std::size_t k = 1; k < occ_begin.size(); ++k) occ_begin[k] += occ_begin[k - 1];
  std::vector<VesselEcho>& echoes = m.echoes;
  std::vector<std::uint32_t>& echo_begin = m.echo_begin;
  echoes.clear();
  echo_begin.assign(f.window + 1, 0);
  for (const RawHit& r : m.raw) {
    const VesselBox& b = boxes[r.vessel_part / 2];
    const double share = 0.5 / std::max<std::uint32_t>(1, f.part_hits[r.vessel_part]);
    const double d = r.range_m;
    const double snr = m.snr_constant * b.rcs_m2 * f.band_rcs * share * r.frac * r.aspect *
                       r.reflect / (d * d * d * d);
    // The leading edge in the cell whose start is nearest the near face, as land and sea
    // (docs/radar.md, "Range"): a receiver reading cell starts places the face within ±½ cell.
    echoes.push_back({r.w, static_cast<std::uint32_t>(r.range_m / f.cell + 0.5), r.range_m,
                      static_cast<float>(snr), 0});
    ++echo_begin[r.w + 1];
  }
  for (std::uint32_t w = 0; w < f.window; ++w) echo_begin[w + 1] += echo_begin[w];
}

// Sub-ray echoes in the same cell of a spoke add up before the beam spreads them; then how
// far in azimuth each shows.
void RadarVideo::merge_cell_echoes(RenderFrame& f) {
  Impl& m = *impl_;
  std::vector<VesselEcho>& echoes = m.echoes;
  std::vector<std::uint32_t>& echo_begin = m.echo_begin;
  std::size_t out_k = 0;
  for (std::uint32_t w = 0; w < f.window; ++w) {
    VesselEcho* b = echoes.data() + echo_begin[w];
    VesselEcho* e = echoes.data() + echo_begin[w + 1];
    echo_begin[w] = static_cast<std::uint32_t>(out_k);
    std::sort(b, e, [](const VesselEcho& x, const VesselEcho& y) { return x.range_m < y.range_m; });
    for (VesselEcho* it = b; it != e; ++it) {
      if (out_k > echo_begin[w] && echoes[out_k - 1].cell == it->cell)
        echoes[out_k - 1].snr += it->snr;
      else
        echoes[out_k++] = *it;
    }
  }
  echo_begin[f.window] = static_cast<std::uint32_t>(out_k);
  echoes.resize(out_k);
  m.echo_reach.assign(f.window, 0);
  for (std::uint32_t w = 0; w < f.window; ++w) {
    for (std::uint32_t k = echo_begin[w]; k < echo_begin[w + 1]; ++k) {
      VesselEcho& e = echoes[k];
      e.reach = reach_within(m.pattern_envelope, e.snr, static_cast<std::uint32_t>(m.k_main));
      m.echo_reach[w] = std::max(m.echo_reach[w], e.reach + 1);
    }
  }
}

// Echoes strong enough for side lobes, summed per group of spokes and cell (kGroup).
void RadarVideo::group_strong_echoes(RenderFrame& f) {
  Impl& m = *impl_;
  const std::int64_t group_phase = f.group_phase;
  std::vector<SideEcho>& strong = m.strong;
  strong.clear();
  for (const VesselEcho& e : m.echoes) {
    if (e.snr * f.side_peak > 0.25f)
      strong.push_back({static_cast<std::int64_t>(e.spoke), e.cell, e.snr, 0});
  }
  std::sort(strong.begin(), strong.end(), [&](const SideEcho& a, const SideEcho& b) {
    const std::int64_t ga = group_of(a, group_phase), gb = group_of(b, group_phase);
    return ga < gb || (ga == gb && (a.cell < b.cell || (a.cell == b.cell && a.spoke < b.spoke)));
  });
  if (strong.empty()) return;
  std::size_t k = 0;
  for (std::size_t i = 1; i < strong.size(); ++i) {
    const bool same_group = group_of(strong[i], group_phase) == group_of(strong[k], group_phase);
    if (same_group && strong[i].cell == strong[k].cell) {
      strong[k].snr += strong[i].snr;
    } else {
      strong[++k] = strong[i];
    }
  }
  strong.resize(k + 1);
  for (auto& e : strong) {
    e.spoke = group_of(e, group_phase) * kGroup + kGroup / 2 - group_phase;
    e.reach = reach_of(m.pattern_envelope, e.snr);
  }
}

// The rows of the deviate tables spoke s of `revolution` reads: receiver noise, rain speckle,
// sea clutter deviates.
struct RadarVideo::SpokeDeviates {
  const float *noise, *rain_speckle, *sea_speckle;
};
inline RadarVideo::SpokeDeviates RadarVideo::spoke_deviates(const RenderFrame& f, std::uint32_t s,
                                                            std::uint64_t revolution) const {
  const Impl& m = *impl_;
  const std::uint64_t h = mix64(seed_ ^ mix64(revolution * 0x10001ull + s));
  const std::size_t span = m.deviates->noise.size() - f.cell_count;
  return {effects_.receiver_noise ? m.deviates->noise.data() + (h % span) : m.zeros.data(),
          m.deviates->speckle.data() + ((h >> 20) % span), m.sea_texture->spoke(s, h >> 40)};
}

// Spoke s into `o`: its echo power per cell in m.buf (and sea clutter in m.sea), then the
// receiver.
VW_CELL_KERNEL void RadarVideo::render_spoke(RenderFrame& f, std::uint32_t s,
                                             std::uint64_t revolution, std::uint8_t* o) {
  Impl& m = *impl_;
  const std::uint32_t w =
      (s + f.azimuth_count - f.window_first) % f.azimuth_count;  // index in the traced window
  // The next spoke's rows of the tables (megabytes in all, out of L2) are fetched meanwhile.
  const SpokeDeviates next =
      spoke_deviates(f, (s + 1) % f.azimuth_count, revolution + (s + 1 == f.azimuth_count ? 1 : 0));
  for (std::uint32_t c = 0; c < f.cell_count; c += 16) {
    __builtin_prefetch(next.noise + c);
    __builtin_prefetch(next.sea_speckle + c);
  }
  // … and its static echoes (its runs' values follow one another in the cache).
  const RunSpan next_span = m.static_spans[(s + 1) % f.azimuth_count];
  if (next_span.begin < next_span.end) {
    const StaticRun& last = m.static_runs[next_span.end - 1];
    const std::uint16_t* v0 = m.static_values.data() + m.static_runs[next_span.begin].value0;
    const std::uint16_t* v1 = m.static_values.data() + last.value0 + (last.c1 - last.c0);
    for (const std::uint16_t* v = v0; v < v1; v += 32) __builtin_prefetch(v);
  }
  lay_static_echoes(f, s);
  subtract_vessel_shadows(f, w);
  add_vessel_echoes(f, w);
  if (!m.strong.empty()) add_side_lobes(f, w);
  SpokeRain rain = rain_along_spoke(f, s);
  if (rain.any) {
    // The next spoke most likely crosses the same rain: its speckle row (read backwards).
    for (std::uint32_t c = f.cell_count - rain.c1; c < f.cell_count - rain.c0; c += 16)
      __builtin_prefetch(next.rain_speckle + c);
    rain_to_linear(f, rain);
  }

  // Per-spoke random offsets into the deviate tables: same (seed, revolution, spoke), same video.
  const SpokeDeviates dev = spoke_deviates(f, s, revolution);
  const float* noise = dev.noise;
  const float* speckle = dev.rain_speckle;
  const float* sea_speckle = dev.sea_speckle;
  // Sea spikes on the sea the antenna sees (wind factor as the clutter's).
  const double t_spoke =
      (static_cast<double>(revolution) + (s + 0.5) / f.azimuth_count) * p_.rotation_period_s;
  for (const SpikeEcho& e : m.sea_spikes->echoes_on(s, t_spoke)) {
    for (std::uint32_t k = m.sea_begin[s]; k < m.sea_begin[s + 1]; ++k) {
      const Run run = m.sea_run(s, k, f.cell_count);
      for (std::uint32_t c = std::max(run.c0, e.c0); c < std::min(run.c1, e.c1); ++c)
        m.buf[c] += e.power * m.wind_factor[s];
    }
  }
  // Spokes without rain and FTC take sea clutter run by run in the receiver; the others
  // through m.sea.
  const bool sea_by_runs = !rain.any && f.ftc_cells == 0;
  if (!sea_by_runs) fill_sea_clutter(f, s);
  if (rain.any) apply_rain(f, rain, speckle);
  add_interference(f, s, revolution);
  receive(f, s, sea_by_runs, noise, sea_speckle, o);
  ++counters_.spokes;
}

// The static echoes of spoke s into m.buf, from its runs of bfloat16.
inline void RadarVideo::lay_static_echoes(const RenderFrame& f, std::uint32_t s) {
  Impl& m = *impl_;
  float* buf = m.buf.data();
  const std::int64_t shift = m.shifted ? m.shift_cells[s] : 0;
  const auto n = static_cast<std::int64_t>(f.cell_count);
  std::uint32_t zero_from = 0;  // cells before the next run are zero
  for (std::uint32_t k = m.static_spans[s].begin; k < m.static_spans[s].end; ++k) {
    const StaticRun& run = m.static_runs[k];
    // Cells [c0, c1) of the cache land at [c0 + shift, c1 + shift) of the spoke.
    const auto c0 = static_cast<std::uint32_t>(std::clamp<std::int64_t>(run.c0 + shift, 0, n));
    const auto c1 = static_cast<std::uint32_t>(std::clamp<std::int64_t>(run.c1 + shift, 0, n));
    if (c0 >= c1) continue;
    std::fill(buf + zero_from, buf + c0, 0.0f);
    const std::uint16_t* v = m.static_values.data() + run.value0 - run.c0 - shift;
    for (std::uint32_t c = c0; c < c1; ++c)
      buf[c] = std::bit_cast<float>(static_cast<std::uint32_t>(v[c]) << 16);
    zero_from = c1;
  }
  std::fill(buf + zero_from, buf + f.cell_count, 0.0f);
}

// Static echoes minus what vessels in window spoke w hide behind them (a cell counts as hidden
// in a sub-ray when a vessel in front rises above the land top there). Only cells of the static
// runs change (elsewhere the static echo is zero), and their static echo is read again from the
// cache, as lay_static_echoes laid it.
inline void RadarVideo::subtract_vessel_shadows(const RenderFrame& f, std::uint32_t w) {
  Impl& m = *impl_;
  const std::uint32_t cell_count = f.cell_count;
  const double cell = f.cell;
  const int n_sub = f.n_sub;
  const std::vector<std::uint32_t>& occ_begin = m.occluder_begin;
  float* buf = m.buf.data();
  const std::uint32_t s = (f.window_first + w) % f.azimuth_count;
  const std::int64_t shift = m.shifted ? m.shift_cells[s] : 0;
  const auto n = static_cast<std::int64_t>(cell_count);
  const RunSpan span = m.static_spans[s];
  const std::size_t sub0 = static_cast<std::size_t>(w) * n_sub;
  const float share = 1.0f / static_cast<float>(n_sub);
  // buf[c] −= static[c]·share over [c0, c1), run by run.
  const auto subtract = [&](std::uint32_t c0, std::uint32_t c1) {
    for (std::uint32_t k = span.begin; k < span.end; ++k) {
      const StaticRun& run = m.static_runs[k];
      const auto r0 = static_cast<std::uint32_t>(std::clamp<std::int64_t>(run.c0 + shift, 0, n));
      if (r0 >= c1) break;
      const auto r1 = static_cast<std::uint32_t>(std::clamp<std::int64_t>(run.c1 + shift, 0, n));
      const std::uint32_t lo = std::max(c0, r0), hi = std::min(c1, r1);
      const std::uint16_t* v = m.static_values.data() + run.value0 - run.c0 - shift;
      for (std::uint32_t c = lo; c < hi; ++c)
        buf[c] -= std::bit_cast<float>(static_cast<std::uint32_t>(v[c]) << 16) * share;
    }
  };
  for (int j = 0; j < n_sub; ++j) {
    const Occluder* occ = m.occluders.data() + occ_begin[sub0 + j];
    const std::size_t n_occ = occ_begin[sub0 + j + 1] - occ_begin[sub0 + j];
    // Behind occluder k (elevation rising with k) until the land top rises above it or the
    // next occluder takes over; land_e rises with range where it matters (antenna above land).
    for (std::size_t k = 0; k < n_occ; ++k) {
      const auto c0 = std::min<std::uint32_t>(
          cell_count, static_cast<std::uint32_t>(occ[k].range_m / cell) + 1);
      const std::uint32_t stop =
          k + 1 < n_occ ? std::min<std::uint32_t>(
                              cell_count, static_cast<std::uint32_t>(occ[k + 1].range_m / cell) + 1)
                        : cell_count;
      const float e = occ[k].max_e;
      const float* end = std::partition_point(m.land_e.data() + c0, m.land_e.data() + stop,
                                              [e](float v) { return v <= e; });
      const auto c1 = static_cast<std::uint32_t>(end - m.land_e.data());
      if (c0 < c1) subtract(c0, c1);
    }
  }
}

// Vessel echoes of the main-lobe neighbours of window spoke w through the beam pattern, as far
// as each one reaches.
inline void RadarVideo::add_vessel_echoes(const RenderFrame& f, std::uint32_t w) {
  Impl& m = *impl_;
  const std::uint32_t cell_count = f.cell_count;
  float* buf = m.buf.data();
  const std::vector<VesselEcho>& echoes = m.echoes;
  const std::vector<std::uint32_t>& echo_begin = m.echo_begin;
  const std::uint32_t pulse = static_cast<std::uint32_t>(m.pulse_cells);
  auto splat = [&](const VesselEcho& e, std::uint32_t offset) {
    const float v = e.snr * m.pattern[offset];
    if (v < 0.05f || e.cell >= cell_count)
      return;  // 5 % of the noise power: nothing a display shows
    const std::uint32_t c1 = std::min(cell_count, e.cell + pulse);
    for (std::uint32_t c = e.cell; c < c1; ++c) buf[c] = scalar_sum(buf[c], v);
  };
  for (int o = -m.k_main; o <= m.k_main; ++o) {
    const std::int64_t t = static_cast<std::int64_t>(w) + o;
    if (t < 0 || t >= static_cast<std::int64_t>(f.window)) continue;
    const auto ao = static_cast<std::uint32_t>(std::abs(o));
    if (ao >= m.echo_reach[static_cast<std::size_t>(t)]) continue;  // none reaches spoke w
    for (std::uint32_t k = echo_begin[static_cast<std::size_t>(t)];
         k < echo_begin[static_cast<std::size_t>(t) + 1]; ++k) {
      if (ao <= echoes[k].reach) splat(echoes[k], ao);
    }
  }
}

// Side lobes at window spoke w: between the two sample rows around it. Within the main lobe
// the level of the first side lobe is used (far below the main lobe there), so the
// interpolation does not dim the first side lobes.
inline void RadarVideo::add_side_lobes(RenderFrame& f, std::uint32_t w) {
  Impl& m = *impl_;
  float* buf = m.buf.data();
  const std::int64_t g0 =
      static_cast<std::int64_t>(w) - (static_cast<std::int64_t>(w) + f.side_phase) % kSideStep;
  if (f.side_a.spoke != g0) {
    if (f.side_b.spoke == g0)
      std::swap(f.side_a, f.side_b);
    else
      fill_side_row(f, f.side_a, g0);
  }
  if (f.side_b.spoke != g0 + kSideStep) fill_side_row(f, f.side_b, g0 + kSideStep);
  const float fr =
      static_cast<float>(static_cast<std::int64_t>(w) - g0) / static_cast<float>(kSideStep);
  const float* ra = f.side_a.cells->data();
  const float* rb = f.side_b.cells->data();
  const std::vector<std::uint64_t>& ba = *f.side_a.blocks;
  const std::vector<std::uint64_t>& bb = *f.side_b.blocks;
  for (std::size_t word = 0; word < ba.size(); ++word) {
    for (std::uint64_t bits = ba[word] | bb[word]; bits != 0; bits &= bits - 1) {
      const auto c0 = static_cast<std::uint32_t>((word * 64 + std::countr_zero(bits)) * kSideBlock);
      const std::uint32_t c1 = std::min(f.cell_count, c0 + kSideBlock);
      for (std::uint32_t c = c0; c < c1; ++c) buf[c] += (1.0f - fr) * ra[c] + fr * rb[c];
    }
  }
}

// The side lobes of the strong echoes at window spoke g into a sample row.
inline void RadarVideo::fill_side_row(const RenderFrame& f, SideRow& row, std::int64_t g) {
  Impl& m = *impl_;
  const std::uint32_t cell_count = f.cell_count;
  const std::vector<SideEcho>& strong = m.strong;
  float* cells = row.cells->data();
  std::vector<std::uint64_t>& blocks = *row.blocks;
  for (std::size_t word = 0; word < blocks.size(); ++word) {
    for (std::uint64_t bits = blocks[word]; bits != 0; bits &= bits - 1) {
      const auto c0 = static_cast<std::uint32_t>((word * 64 + std::countr_zero(bits)) * kSideBlock);
      std::fill(cells + c0, cells + std::min(cell_count, c0 + kSideBlock), 0.0f);
    }
    blocks[word] = 0;
  }
  row.spoke = g;
  const auto lo = std::lower_bound(strong.begin(), strong.end(), g - m.k_side,
                                   [](const SideEcho& e, std::int64_t v) { return e.spoke < v; });
  for (auto it = lo; it != strong.end() && it->spoke <= g + m.k_side; ++it) {
    const auto ao = static_cast<std::uint32_t>(std::abs(g - it->spoke));
    if (ao > it->reach || it->cell >= cell_count) continue;
    const float v =
        it->snr * (ao > static_cast<std::uint32_t>(m.k_main) ? m.pattern[ao] : f.side_peak);
    if (v < 0.05f) continue;
    const std::uint32_t c1 =
        std::min(cell_count, it->cell + static_cast<std::uint32_t>(m.pulse_cells));
    for (std::uint32_t c = it->cell; c < c1; ++c) cells[c] = scalar_sum(cells[c], v);
    for (std::uint32_t b = it->cell / kSideBlock; b <= (c1 - 1) / kSideBlock; ++b)
      blocks[b / 64] |= std::uint64_t{1} << (b % 64);
  }
}

// Rain cells along spoke s: two-way attenuation (dB per cell, summed) and volume clutter, over
// the cells the rain covers.
inline RadarVideo::SpokeRain RadarVideo::rain_along_spoke(RenderFrame& f, std::uint32_t s) {
  Impl& m = *impl_;
  const std::uint32_t cell_count = f.cell_count;
  const double cell = f.cell;
  const double dx = m.directions->spoke_dx[s], dy = m.directions->spoke_dy[s];
  SpokeRain rain{false, cell_count, 0, 1.0f};
  for (std::size_t q = 0; q < effects_.rain.size(); ++q) {
    const RainCell& rc = effects_.rain[q];
    const double cx = rc.x_m - x_m_, cy = rc.y_m - y_m_;
    const double along = cx * dx + cy * dy, across2 = cx * cx + cy * cy - along * along;
    const double r2 = rc.radius_m * rc.radius_m;
    if (across2 >= r2) continue;
    const double half = std::sqrt(r2 - across2);
    const double t0 = std::max(0.0, along - half), t1 = std::min(f.max_range, along + half);
    if (t1 <= t0) continue;
    if (!rain.any) {
      std::fill(f.rain_att.begin(), f.rain_att.end(), 0.0f);
      std::fill(f.rain_clutter.begin(), f.rain_clutter.end(), 0.0f);
      rain.any = true;
    }
    const auto c0 = static_cast<std::uint32_t>(t0 / cell);
    const auto c1 = std::min<std::uint32_t>(cell_count, static_cast<std::uint32_t>(t1 / cell) + 1);
    rain.c0 = std::min(rain.c0, c0);
    rain.c1 = std::max(rain.c1, c1);
    const float att_db = m.rain_att_db_per_cell[q], eta = m.rain_eta[q];
    for (std::uint32_t c = c0; c < c1; ++c) {
      f.rain_att[c] += att_db;
      f.rain_clutter[c] += eta * m.rain_volume[c];
    }
  }
  return rain;
}

// Cumulative attenuation in dB -> linear factor per cell; behind the rain the attenuation
// stays what it reached.
inline void RadarVideo::rain_to_linear(RenderFrame& f, SpokeRain& rain) {
  float* rain_att = f.rain_att.data();
  float last_here = -1.0f, half = 1.0f, whole = 1.0f, linear = 1.0f;
  for (std::uint32_t c = rain.c0; c < rain.c1; ++c) {
    const float here = rain_att[c];
    if (here == 0.0f) {
      rain_att[c] = linear;
      continue;
    }
    if (here != last_here) {  // rates are piecewise constant: one pow per rain cell
      last_here = here;
      half = std::pow(10.0f, -0.5f * here / 10.0f);
      whole = half * half;
    }
    rain_att[c] = linear * half;
    linear *= whole;
  }
  rain.behind = linear;
}

// Sea clutter where the sea is seen into m.sea; wind: ~ +3 dB upwind, −3 dB downwind.
inline void RadarVideo::fill_sea_clutter(const RenderFrame& f, std::uint32_t s) {
  Impl& m = *impl_;
  float* sea = m.sea.data();
  std::fill(sea, sea + f.cell_count, 0.0f);
  if (effects_.sea_clutter) {
    const float wind = m.wind_factor[s];
    for (std::uint32_t k = m.sea_begin[s]; k < m.sea_begin[s + 1]; ++k) {
      const Run run = m.sea_run(s, k, f.cell_count);
      for (std::uint32_t c = run.c0; c < run.c1; ++c) sea[c] = m.sea_mean[c] * wind;
    }
  }
}

// Attenuation of everything behind the rain, the rain's own (spiky) clutter.
inline void RadarVideo::apply_rain(const RenderFrame& f, const SpokeRain& rain,
                                   const float* speckle) {
  Impl& m = *impl_;
  const std::uint32_t cell_count = f.cell_count;
  float* buf = m.buf.data();
  float* sea = m.sea.data();
  const float* rain_att = f.rain_att.data();
  const float* rain_clutter = f.rain_clutter.data();
  for (std::uint32_t c = rain.c0; c < rain.c1; ++c) {
    buf[c] = (buf[c] + rain_clutter[c] * speckle[cell_count - 1 - c]) * rain_att[c];
    sea[c] *= rain_att[c];
  }
  const float rain_behind = rain.behind;
  for (std::uint32_t c = rain.c1; c < cell_count; ++c) {
    buf[c] *= rain_behind;
    sea[c] *= rain_behind;
  }
}

namespace {
// std::fmod(x, 1.0), the same bits: for x > 0 the fraction x − ⌊x⌋ is exact, as fmod's result
// is, and a floor is far cheaper than fmod (two per interferer and spoke).
inline double fraction_of(double x) { return x > 0.0 ? x - std::floor(x) : std::fmod(x, 1.0); }
}  // namespace

// Interference: another radar's pulses, strong while its beam sweeps over us.
inline void RadarVideo::add_interference(const RenderFrame& f, std::uint32_t s,
                                         std::uint64_t revolution) {
  Impl& m = *impl_;
  const std::uint32_t azimuth_count = f.azimuth_count, cell_count = f.cell_count;
  const double cell = f.cell;
  float* buf = m.buf.data();
  const double t_spoke =
      (static_cast<double>(revolution) + (s + 0.5) / azimuth_count) * p_.rotation_period_s;
  for (std::size_t q = 0; q < effects_.interferers.size(); ++q) {
    const Interferer& fi = effects_.interferers[q];
    const InterfererView& view = m.interferer_views[q];
    const double their_pointing =
        2.0 * kPi * fraction_of(t_spoke / fi.rotation_period_s + 0.37 * static_cast<double>(q));
    const double g_them = view.their_gain(core::wrap_pi(their_pointing - view.to_us_rad));
    const double level = view.level * g_them * view.our_gain[s];
    if (level < 1.0) continue;
    const double phase = fraction_of(t_spoke * fi.prf_hz + 0.5 * static_cast<double>(q));
    const double delay_s = (1.0 - phase) / fi.prf_hz;
    const double r = delay_s * kSpeedOfLightMps / 2.0;
    if (r >= f.max_range) continue;
    const auto c0 = static_cast<std::uint32_t>(r / cell);
    for (std::uint32_t c = c0;
         c < std::min<std::uint32_t>(cell_count, c0 + static_cast<std::uint32_t>(fi.pulse_cells));
         ++c) {
      buf[c] += static_cast<float>(level);
    }
  }
}

// Receiver: STC, gain, log, (FTC), quantisation, into `o`.
inline void RadarVideo::receive(RenderFrame& f, std::uint32_t s, bool sea_by_runs,
                                const float* noise, const float* speckle, std::uint8_t* o) {
  Impl& m = *impl_;
  const std::uint32_t cell_count = f.cell_count;
  const float cpdb = f.cpdb, gain_db = f.gain_db;
  const float* buf = m.buf.data();
  const float* sea = m.sea.data();
  const float top = static_cast<float>(f.max_count);
  const float* stc = m.stc_gain.data();
  const CountScale scale{gain_db, cpdb, top};
  const CountKernel kernel = m.count_kernel;
  if (sea_by_runs) {
    std::uint32_t c = 0;
    if (effects_.sea_clutter) {
      for (std::uint32_t k = m.sea_begin[s]; k < m.sea_begin[s + 1]; ++k) {
        const Run run = m.sea_run(s, k, cell_count);
        const std::uint32_t c0 = std::max(c, run.c0), c1 = std::max(c0, run.c1);
        counts_dry(kernel, c0 - c, buf + c, noise + c, stc + c, scale, o + c);
        counts_sea(kernel, c1 - c0, buf + c0, m.sea_mean.data() + c0, m.wind_factor[s],
                   speckle + c0, noise + c0, stc + c0, scale, o + c0);
        c = c1;
      }
    }
    counts_dry(kernel, cell_count - c, buf + c, noise + c, stc + c, scale, o + c);
  } else if (f.ftc_cells == 0) {
    counts_general(kernel, cell_count, buf, sea, speckle, noise, stc, scale, o);
  } else {
    receive_with_ftc(f, noise, speckle, o);
  }
}

// The receiver with the differentiator (FTC): subtract the mean of the preceding cells.
inline void RadarVideo::receive_with_ftc(RenderFrame& f, const float* noise, const float* speckle,
                                         std::uint8_t* o) {
  Impl& m = *impl_;
  const std::uint32_t cell_count = f.cell_count;
  const int ftc_cells = f.ftc_cells;
  const float cpdb = f.cpdb, gain_db = f.gain_db;
  const float top = static_cast<float>(f.max_count);
  const float* buf = m.buf.data();
  const float* sea = m.sea.data();
  float* logv = f.logv.data();
  const float db_per_log2 = 3.0102999566f;
  for (std::uint32_t c = 0; c < cell_count; ++c) {
    const float p = (buf[c] + sea[c] * speckle[c] + noise[c]) * m.stc_gain[c];
    logv[c] = (db_per_log2 * fast_log2(std::max(p, 1e-6f)) + gain_db) * cpdb;
  }
  float sum = 0.0f;
  for (std::uint32_t c = 0; c < cell_count; ++c) {
    const auto n = std::min<std::uint32_t>(c, static_cast<std::uint32_t>(ftc_cells));
    const float mean = n > 0 ? sum / static_cast<float>(n) : 0.0f;
    const float v = logv[c] - std::max(0.0f, mean);
    sum += logv[c];
    if (c >= static_cast<std::uint32_t>(ftc_cells))
      sum -= logv[c - static_cast<std::uint32_t>(ftc_cells)];
    o[c] = static_cast<std::uint8_t>(std::min(std::max(v, 0.0f), top));
  }
}

}  // namespace vw::radar

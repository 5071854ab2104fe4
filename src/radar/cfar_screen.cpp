#include "radar/cfar_screen.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "radar/x86_intrinsics.h"

namespace vw::radar {

SimdLevel best_simd_level() {
#if defined(VW_X86_INTRINSICS)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return SimdLevel::kAvx512;
  return __builtin_cpu_supports("avx2") ? SimdLevel::kAvx2 : SimdLevel::kSse2;
#else
  return SimdLevel::kScalar;
#endif
}

CfarScreen::CfarScreen(int guard_cells, int training_cells, int min_count, double need_counts,
                       const std::vector<float>& power_of_count, double alpha, SimdLevel level)
    : g_(guard_cells),
      t_(training_cells),
      min_count_(min_count),
      need_counts_(need_counts),
      level_(level) {
#if !defined(VW_X86_INTRINSICS)
  level_ = SimdLevel::kScalar;
#endif
  pad_ = (g_ + t_ + 32 + 31) / 32 * 32;
  tail_ = pad_ + 640;  // the sparse table of mark_avx2 reads this far
  const int n = 2 * t_;
  // 16-bit lanes hold a window's count sum (≤ 2t·255 < 2¹⁶) and c·n − sum (|·| ≤ 255·n ≤ 32767).
  vector_ok_ = t_ >= 1 && t_ <= 64 && g_ >= 0 && min_count_ >= 1 && min_count_ <= 255;
  if (std::isfinite(need_counts_)) {
    none_pass_ = need_counts_ >= 255.0;  // c·n − sum ≤ 255·n
    inner_bound_ =
        static_cast<std::int16_t>(std::clamp(std::floor(need_counts_ * n), -32768.0, 32767.0));
    need_floor_ = static_cast<std::int16_t>(std::clamp(std::floor(need_counts_), -256.0, 255.0));
  } else {
    // −∞: every cell of min_count passes (c·n − sum ≥ −255·n lies above both bounds).
    inner_bound_ = -32768;
    need_floor_ = -256;
  }
  if (!vector_ok_) level_ = SimdLevel::kScalar;
  // The window's largest power alone: detected ⇒ p > α·p(M)/2t for M the largest training count
  // (fewer training cells at the spoke's ends only raise α/n). Over every M, the least c that
  // passes, as an offset from M (kept a little low for the roundings of the exact test).
  const int levels = static_cast<int>(power_of_count.size());
  max_offset_ = -255;
  if (levels == 256 && alpha > 0) {
    int offset = 255;
    for (int top = 0; top < levels; ++top) {
      const double need = alpha *
                          static_cast<double>(power_of_count[static_cast<std::size_t>(top)]) /
                          (2 * t_) * (1.0 - 1e-9);
      int c = 0;
      while (c < levels &&
             !(static_cast<double>(power_of_count[static_cast<std::size_t>(c)]) > need))
        ++c;
      offset = std::min(offset, c - top);
    }
    max_offset_ = std::clamp(offset, -255, 255);
  }
  // The sum screen (radar/cfar_screen.h): the tables from the power table itself (p(0) = 1), so
  // that p̂ is p within a few roundings for an exponential law (any law stays correct: ρ is
  // measured).
  const double top = levels > 1 ? static_cast<double>(power_of_count.back()) : 0.0;
  if (level_ >= SimdLevel::kAvx2 && levels == 256 && power_of_count[0] == 1.0f && top > 1.0 &&
      top < 1e30 && alpha >= 1.0) {
    const bool wide = level_ == SimdLevel::kAvx512;
    auto entry = [&](int c) { return power_of_count[static_cast<std::size_t>(c)]; };
    if (wide) {
      for (int k = 0; k < 16; ++k) {
        table_high_.push_back(entry(16 * k));
        table_low_.push_back(entry(k));
      }
    } else {
      for (int k = 0; k < 8; ++k) {
        table_high_.push_back(entry(std::min(255, 64 * k)));
        table_mid_.push_back(entry(8 * k));
        table_low_.push_back(entry(k));
      }
    }
    double rho_lo = std::numeric_limits<double>::infinity(), rho_hi = 0;  // of p / p̂
    for (int c = 0; c < levels; ++c) {
      // In float, in the kernels' order.
      const float approximate = wide ? table_high_[static_cast<std::size_t>(c >> 4)] *
                                           table_low_[static_cast<std::size_t>(c & 15)]
                                     : (table_high_[static_cast<std::size_t>(c >> 6)] *
                                        table_mid_[static_cast<std::size_t>((c >> 3) & 7)]) *
                                           table_low_[static_cast<std::size_t>(c & 7)];
      const double ratio = static_cast<double>(entry(c)) / static_cast<double>(approximate);
      rho_lo = std::min(rho_lo, ratio);
      rho_hi = std::max(rho_hi, ratio);
    }
    // Detected ⇒ p > α·Σp/n ⇒ p̂ > α·ρ_lo/(n·ρ_hi)·Σp̂; the float sums (at most 16 additions
    // deep for t ≤ 64, each rounding up by at most 2⁻²⁴) and the product with the factor stay
    // far inside the margin of 10⁻⁵.
    factor_by_n_.assign(static_cast<std::size_t>(n + 1),
                        std::numeric_limits<float>::infinity());  // n = 0: never detected
    bool finite = true;
    for (int cells = 1; cells <= n; ++cells) {
      const double factor = alpha * rho_lo / (cells * rho_hi) * (1.0 - 1e-5);
      const float rounded = std::nextafter(static_cast<float>(factor), 0.0f);
      finite = finite && std::isfinite(factor) && std::isfinite(rounded) && rounded > 0 &&
               static_cast<double>(rounded) <= factor;
      factor_by_n_[static_cast<std::size_t>(cells)] = rounded;
    }
    sum_screen_ = finite && rho_lo > 0.5 && rho_hi < 2.0;
  }
  if (level_ == SimdLevel::kAvx512 && !sum_screen_) level_ = SimdLevel::kAvx2;
}

bool CfarScreen::load(const std::uint8_t* counts, int cells, std::span<const CellRun> blanked) {
  cells_ = cells;
  first_ = last_ = -1;
  // Zeros before and after (the kernels read up to the tail's length beyond the spoke); only a
  // shorter spoke than the last leaves counts behind it to clear.
  const auto size = static_cast<std::size_t>(pad_ + cells + tail_);
  if (padded_.size() < size) padded_.resize(size, 0);
  std::uint8_t* copy = padded_.data() + pad_;
  std::memcpy(copy, counts, static_cast<std::size_t>(cells));
  if (cells < zeroed_from_)
    std::memset(copy + cells, 0, static_cast<std::size_t>(zeroed_from_ - cells));
  zeroed_from_ = cells;
  for (const CellRun& run : blanked) {
    const auto lo = std::min<std::uint32_t>(run.lo, static_cast<std::uint32_t>(cells));
    const auto hi = std::min<std::uint32_t>(run.hi, static_cast<std::uint32_t>(cells));
    if (lo < hi) std::memset(copy + lo, 0, hi - lo);
  }
  // The first and the last cell of min_count, by blocks of 32 (their maximum vectorises).
  const auto threshold = static_cast<std::uint8_t>(std::min(min_count_, 255));
  if (min_count_ > 255) return false;
  constexpr int kBlock = 32;
  auto block_has_candidate = [&](int b0) {
    std::uint8_t largest = 0;
    for (int k = b0; k < b0 + kBlock; ++k) largest = std::max(largest, copy[k]);  // zero padded
    return largest >= threshold;
  };
  for (int b0 = 0; b0 < cells && first_ < 0; b0 += kBlock) {
    if (!block_has_candidate(b0)) continue;
    for (int k = b0; k < std::min(cells, b0 + kBlock) && first_ < 0; ++k)
      if (copy[k] >= threshold) first_ = k;
  }
  if (first_ < 0) return false;
  for (int b1 = cells; last_ < 0; b1 -= kBlock) {
    if (!block_has_candidate(b1 - kBlock)) continue;
    for (int k = b1 - 1; k >= b1 - kBlock && last_ < 0; --k)
      if (copy[k] >= threshold) last_ = k;
  }
  return true;
}

void CfarScreen::mark() {
  bits_.assign(static_cast<std::size_t>((last_ - first_) / 32 + 1), 0);
  if (none_pass_ || first_ < 0) return;
#if defined(VW_X86_INTRINSICS)
  if (sum_screen_ && level_ == SimdLevel::kAvx512) return mark_sums_avx512();
  if (sum_screen_) return mark_sums_avx2();
  if (level_ >= SimdLevel::kAvx2) return mark_avx2();
  if (level_ == SimdLevel::kSse2) return mark_sse2();
#endif
  mark_scalar();
}

// The plain form: a prefix sum of the counts in 32 bits; the bound ⌊need·n⌋ for each window
// size n (a cell without training cells is never detected).
void CfarScreen::mark_scalar() {
  const std::uint8_t* c = counts();
  const int k0 = first_ - g_ - t_, k1 = last_ + g_ + t_ + 1;  // zero padded beyond the spoke
  if (prefix32_.size() < static_cast<std::size_t>(k1 - k0) + 1)
    prefix32_.resize(static_cast<std::size_t>(k1 - k0) + 1);
  std::int32_t* p = prefix32_.data() - k0;  // p[k]: the counts of [k0, k)
  p[k0] = 0;
  for (int k = k0; k < k1; ++k) p[k + 1] = p[k] + c[k];
  auto mark_cell = [&](int i) {
    bits_[static_cast<std::size_t>((i - first_) / 32)] |= std::uint32_t{1} << ((i - first_) % 32);
  };
  auto screen_one = [&](int i) {
    if (c[i] < min_count_) return;
    const int n = std::clamp(i - g_, 0, t_) + std::clamp(cells_ - i - g_ - 1, 0, t_);
    if (n == 0) return;
    const std::int32_t rest = (p[i - g_] - p[i - g_ - t_]) + (p[i + g_ + 1 + t_] - p[i + g_ + 1]);
    if (static_cast<double>(c[i] * n - rest) > need_counts_ * n) mark_cell(i);
  };
  // Away from the ends every window is whole: n = 2t and the bound ⌊need·2t⌋ (lhs is an integer).
  const int inner0 = std::max(first_, g_ + t_), inner1 = std::min(last_ + 1, cells_ - g_ - t_);
  for (int i = first_; i < std::min(inner0, last_ + 1); ++i) screen_one(i);
  if (inner0 < inner1) {
    const int n = 2 * t_;
    const double bound = std::floor(need_counts_ * n);
    const std::int32_t k_bound =
        bound < -1e9 ? std::numeric_limits<std::int32_t>::min() : static_cast<std::int32_t>(bound);
    // A block word at a time, built in a register: setting the bits one by one in memory
    // chains every cell on the store before it.
    for (int b0 = inner0; b0 < inner1;) {
      const int m = (b0 - first_) / 32, b1 = std::min(inner1, first_ + 32 * (m + 1));
      std::uint32_t word = 0;
      for (int i = b0; i < b1; ++i) {
        const std::int32_t rest =
            (p[i - g_] - p[i - g_ - t_]) + (p[i + g_ + 1 + t_] - p[i + g_ + 1]);
        const bool pass =
            (c[i] >= min_count_) & (static_cast<std::int32_t>(c[i]) * n - rest > k_bound);
        word |= static_cast<std::uint32_t>(pass) << ((i - first_) % 32);
      }
      bits_[static_cast<std::size_t>(m)] |= word;
      b0 = b1;
    }
  }
  for (int i = std::max(inner1, inner0); i <= last_; ++i) screen_one(i);
}

#if defined(VW_X86_INTRINSICS)

namespace {

// A cell index for 16-bit lanes: beyond ±20,000 every window is whole on that side.
short clamp_index(int v) { return static_cast<short>(std::clamp(v, -20000, 20000)); }

__attribute__((target("avx2"))) inline __m256i load16(const std::uint16_t* q) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q));
}

__attribute__((target("avx2"))) inline __m256i load32(const std::uint8_t* q) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q));
}

inline __m128i load8(const std::uint16_t* q) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
}

}  // namespace

// The windows of the cells [i, i + 8 · lanes) from the 16-bit prefix (p[k]: the counts before
// cell k, modulo 2¹⁶), and the training cells each has: 2t away from the spoke's ends.
__attribute__((target("avx2"))) void CfarScreen::mark_avx2() {
  const std::uint8_t* c = counts();
  const int blocks = static_cast<int>(bits_.size());
  const int k0 = first_ - g_ - t_, k1 = first_ + 32 * blocks + g_ + t_ + 1;
  if (prefix_.size() < static_cast<std::size_t>(k1 - k0) + 1 + 16)
    prefix_.resize(static_cast<std::size_t>(k1 - k0) + 1 + 16);
  std::uint16_t* p = prefix_.data() - k0;
  p[k0] = 0;
  // Prefix sums 16 cells at a time: within each 128-bit lane by shifts, then the low lane's
  // total into the high lane, then the carry of the cells before.
  const __m256i word7 =
      _mm256_setr_epi8(14, 15, 14, 15, 14, 15, 14, 15, 14, 15, 14, 15, 14, 15, 14, 15, 14, 15, 14,
                       15, 14, 15, 14, 15, 14, 15, 14, 15, 14, 15, 14, 15);
  __m256i carry = _mm256_setzero_si256();
  for (int k = k0; k < k1; k += 16) {
    __m256i x = _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(c + k)));
    x = _mm256_add_epi16(x, _mm256_slli_si256(x, 2));
    x = _mm256_add_epi16(x, _mm256_slli_si256(x, 4));
    x = _mm256_add_epi16(x, _mm256_slli_si256(x, 8));
    const __m256i lane_totals = _mm256_shuffle_epi8(x, word7);
    x = _mm256_add_epi16(x, _mm256_permute2x128_si256(lane_totals, lane_totals, 0x08));
    const __m256i totals = _mm256_shuffle_epi8(x, word7);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p + k + 1), _mm256_add_epi16(x, carry));
    carry = _mm256_add_epi16(carry, _mm256_permute2x128_si256(totals, totals, 0x11));
  }
  // The largest count of each window of t from k on (a sparse table: levels of 2^j cells, each
  // from two of the level below; two overlapping 2^J ≤ t make t), for the window starts
  // [k0, k1). Level j is computed on [k0, k0 + span − 64·j): each 32-cell chunk reads at most
  // 32 + 2^(j−1) ≤ 64 cells of the level below, all within its range.
  int top = 1, levels = 0;
  while (2 * top <= t_) {
    top *= 2;
    ++levels;
  }
  const int span = k1 - k0 + 96 + 64 * levels;
  if (max_levels_.size() < static_cast<std::size_t>(span) * 2)
    max_levels_.resize(static_cast<std::size_t>(span) * 2);
  const std::uint8_t* window_max = c + k0;  // level 0: the counts (zero padded far enough)
  for (int j = 1, width = 1; j <= levels; ++j, width *= 2) {
    std::uint8_t* next = max_levels_.data() + static_cast<std::size_t>(span) * (j % 2);
    for (int k = 0; k < span - 64 * j; k += 32)
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(next + k),
                          _mm256_max_epu8(load32(window_max + k), load32(window_max + k + width)));
    window_max = next;
  }
  const int second = t_ - top;  // offset of the second, overlapping part
  const __m256i inner_n = _mm256_set1_epi16(static_cast<std::int16_t>(2 * t_));
  const __m256i inner_bound = _mm256_set1_epi16(inner_bound_);
  const __m256i need_floor = _mm256_set1_epi16(need_floor_);
  const __m256i min_byte = _mm256_set1_epi8(static_cast<char>(min_count_));
  const __m256i up = _mm256_set1_epi8(static_cast<char>(std::max(0, -max_offset_)));
  const __m256i down = _mm256_set1_epi8(static_cast<char>(std::max(0, max_offset_)));
  const __m256i zero = _mm256_setzero_si256(), t_vec = _mm256_set1_epi16(static_cast<short>(t_));
  const __m256i lane = _mm256_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (int m = 0; m < blocks; ++m) {
    const int i = first_ + 32 * m;
    const __m256i bytes = load32(c + i);
    // c ≥ min_count, and c + offset ≥ the largest training count (saturated: only passes more).
    const std::uint8_t* lead_max = window_max + (i - g_ - t_ - k0);
    const std::uint8_t* lag_max = window_max + (i + g_ + 1 - k0);
    const __m256i largest =
        _mm256_max_epu8(_mm256_max_epu8(load32(lead_max), load32(lead_max + second)),
                        _mm256_max_epu8(load32(lag_max), load32(lag_max + second)));
    const __m256i reach = _mm256_subs_epu8(_mm256_adds_epu8(bytes, up), down);
    const __m256i ok = _mm256_and_si256(_mm256_cmpeq_epi8(_mm256_max_epu8(bytes, min_byte), bytes),
                                        _mm256_cmpeq_epi8(_mm256_max_epu8(reach, largest), reach));
    const auto candidates = static_cast<std::uint32_t>(_mm256_movemask_epi8(ok));
    if (candidates == 0) continue;
    const bool edge = i < g_ + t_ || i + 31 + g_ + t_ >= cells_;
    __m256i pass[2];
    for (int h = 0; h < 2; ++h) {
      const int b = i + 16 * h;
      const __m256i sum =
          _mm256_add_epi16(_mm256_sub_epi16(load16(p + b - g_), load16(p + b - g_ - t_)),
                           _mm256_sub_epi16(load16(p + b + g_ + 1 + t_), load16(p + b + g_ + 1)));
      const __m256i cw =
          _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(c + b)));
      __m256i n = inner_n, bound = inner_bound;
      if (edge) {
        const __m256i lead = _mm256_adds_epi16(_mm256_set1_epi16(clamp_index(b - g_)), lane);
        const __m256i lag =
            _mm256_subs_epi16(_mm256_set1_epi16(clamp_index(cells_ - b - g_ - 1)), lane);
        n = _mm256_add_epi16(_mm256_min_epi16(_mm256_max_epi16(lead, zero), t_vec),
                             _mm256_min_epi16(_mm256_max_epi16(lag, zero), t_vec));
        bound = _mm256_mullo_epi16(n, need_floor);
      }
      pass[h] = _mm256_cmpgt_epi16(_mm256_sub_epi16(_mm256_mullo_epi16(cw, n), sum), bound);
    }
    const __m256i packed = _mm256_permute4x64_epi64(_mm256_packs_epi16(pass[0], pass[1]), 0xD8);
    bits_[static_cast<std::size_t>(m)] =
        candidates & static_cast<std::uint32_t>(_mm256_movemask_epi8(packed));
  }
}

// The window sums of the sum screen, shared by both widths: p̂ of the span [first − g − t, …)
// is at level 0 of sums_ (the caller fills it), level j holds the sums of 2^j cells from each
// start; the sums of t cells are the levels of t's bits one after the other.
__attribute__((target("avx2"))) const float* CfarScreen::window_sums(float* level0, int length,
                                                                     int stride) {
  int top = 1, levels = 0;
  while (2 * top <= t_) {
    top *= 2;
    ++levels;
  }
  // Level j is right for the starts below stride − 2^j + 1 (each reads the level below 2^(j−1)
  // further on); the reads up to length + t stay inside that.
  const int computed = length + 64;
  for (int j = 1, width = 1; j <= levels; ++j, width *= 2) {
    const float* below = level0 + static_cast<std::size_t>(stride) * (j - 1);
    float* next = level0 + static_cast<std::size_t>(stride) * j;
    for (int k = 0; k < computed; k += 8)
      _mm256_storeu_ps(
          next + k, _mm256_add_ps(_mm256_loadu_ps(below + k), _mm256_loadu_ps(below + k + width)));
  }
  const float* whole = level0 + static_cast<std::size_t>(stride) * levels;
  if (top == t_) return whole;
  float* out = level0 + static_cast<std::size_t>(stride) * (levels + 1);
  for (int k = 0; k < length; k += 8) {
    __m256 sum = _mm256_loadu_ps(whole + k);
    int offset = top;
    for (int j = levels - 1; j >= 0; --j) {
      if (((t_ >> j) & 1) == 0) continue;
      sum = _mm256_add_ps(
          sum, _mm256_loadu_ps(level0 + static_cast<std::size_t>(stride) * j + k + offset));
      offset += 1 << j;
    }
    _mm256_storeu_ps(out + k, sum);
  }
  return out;
}

namespace {

// The distance between two levels of sums_, at least `floats`: 4 KiB less 128 bytes modulo
// 4 KiB, so that a level's load is never taken for one of the last stores to the next level
// (the CPU matches a load to the stores in flight by the address's low 12 bits: 4K aliasing);
// the store of the same low bits lies 31 vectors of 128 bytes back.
int level_stride(int floats) {
  constexpr int kPage = 1024, kBack = 32;  // in floats
  return (floats + kBack + kPage - 1) / kPage * kPage - kBack;
}

// The number of training cells of cell i of a spoke of `cells`.
int training_count(int i, int g, int t, int cells) {
  return std::clamp(i - g, 0, t) + std::clamp(cells - i - g - 1, 0, t);
}

}  // namespace

float* CfarScreen::aligned_sums(std::size_t floats) {
  sums_.resize(floats + 16);
  const auto misaligned = reinterpret_cast<std::uintptr_t>(sums_.data()) % 64;
  return sums_.data() + (misaligned == 0 ? 0 : (64 - misaligned) / sizeof(float));
}

const float* CfarScreen::cell_factors() {
  if (factors_for_cells_ != cells_) {
    factors_for_cells_ = cells_;
    cell_factors_.resize(static_cast<std::size_t>(cells_) + 64);
    for (int i = 0; i < cells_ + 64; ++i)
      cell_factors_[static_cast<std::size_t>(i)] =
          factor_by_n_[static_cast<std::size_t>(training_count(i, g_, t_, cells_))];
  }
  return cell_factors_.data();
}

// The sum screen with AVX2, 8 cells a vector.
__attribute__((target("avx2"))) void CfarScreen::mark_sums_avx2() {
  const std::uint8_t* c = counts();
  const int blocks = static_cast<int>(bits_.size());
  const int g = g_, t = t_, first = first_, k0 = first - g - t;  // k0: index 0 of the sums
  const int length = (32 * blocks + 2 * g + 2 * t + 1 + 7) / 8 * 8;
  const int stride = level_stride(length + 2 * 64 + 16);
  float* level0 = aligned_sums(static_cast<std::size_t>(stride) * 9);
  const __m256 high = _mm256_loadu_ps(table_high_.data()), mid = _mm256_loadu_ps(table_mid_.data()),
               low = _mm256_loadu_ps(table_low_.data());
  // Counts are loaded only up to the spoke's end (the padded copy's tail covers the last 8);
  // the level beyond it is zeroed below.
  const int loaded = std::min(stride, (cells_ - k0 + 7) / 8 * 8);
  for (int k = 0; k < loaded; k += 8) {
    const __m256i cw =
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(c + k0 + k)));
    const __m256 h = _mm256_permutevar8x32_ps(high, _mm256_srli_epi32(cw, 6));
    const __m256 m = _mm256_permutevar8x32_ps(mid, _mm256_srli_epi32(cw, 3));
    _mm256_storeu_ps(level0 + k,
                     _mm256_mul_ps(_mm256_mul_ps(h, m), _mm256_permutevar8x32_ps(low, cw)));
  }
  // Beyond the spoke's ends there are no training cells: p̂ = 0 there.
  for (int k = 0; k < std::min(stride, -k0); ++k) level0[k] = 0;
  for (int k = std::max(0, cells_ - k0); k < stride; ++k) level0[k] = 0;
  const float* lead = window_sums(level0, length, stride);  // cell i's at i − first
  const float* lag = lead + 2 * g + t + 1;
  const float* own = level0 + g + t;
  const float* factors = cell_factors() + first;
  const std::uint8_t* cells = c + first;
  const __m256i below = _mm256_set1_epi32(min_count_ - 1);
  std::uint32_t* words = bits_.data();
  for (int m = 0; m < blocks; ++m) {
    std::uint32_t word = 0;
    for (int q = 0; q < 4; ++q) {
      const int at = 32 * m + 8 * q;
      const __m256 sum = _mm256_add_ps(_mm256_loadu_ps(lead + at), _mm256_loadu_ps(lag + at));
      const __m256 above = _mm256_cmp_ps(
          _mm256_loadu_ps(own + at), _mm256_mul_ps(_mm256_loadu_ps(factors + at), sum), _CMP_GT_OQ);
      const __m256i cw =
          _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(cells + at)));
      const __m256 keep = _mm256_and_ps(above, _mm256_castsi256_ps(_mm256_cmpgt_epi32(cw, below)));
      word |= static_cast<std::uint32_t>(_mm256_movemask_ps(keep)) << (8 * q);
    }
    words[m] = word;
  }
}

namespace {

// Lanes [shift, 16) of a, then [0, shift) of b: the 16 floats `shift` on from a's first.
template <int Shift>
__attribute__((target("avx512f"))) inline __m512 floats_on(__m512 a, __m512 b) {
  return _mm512_castsi512_ps(
      _mm512_alignr_epi32(_mm512_castps_si512(b), _mm512_castps_si512(a), Shift));
}

// next[u] = below[u] + below[u + Width] for the `vectors` vectors of 16 from u = 0. Only whole
// vectors where they were stored are loaded (a load across two recent stores waits for them).
template <int Width>
__attribute__((target("avx512f"))) void add_floats_on(const float* below, float* next,
                                                      int vectors) {
  for (int v = 0; v < vectors; ++v) {
    const float* at = below + 16 * v;
    const __m512 a = _mm512_loadu_ps(at);
    __m512 on;
    if constexpr (Width < 16)
      on = floats_on<Width>(a, _mm512_loadu_ps(at + 16));
    else
      on = _mm512_loadu_ps(at + Width);
    _mm512_storeu_ps(next + 16 * v, _mm512_add_ps(a, on));
  }
}

// The 16 floats from base + offset (offset ≥ 0) from the two whole vectors they lie in; `lanes`
// holds lane + offset % 16.
struct FloatsAt {
  int vector;
  __m512i lanes;
};

__attribute__((target("avx512f"))) FloatsAt floats_at(int offset) {
  return {offset / 16,
          _mm512_add_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                           _mm512_set1_epi32(offset % 16))};
}

__attribute__((target("avx512f"))) inline __m512 load_at(const float* base, int v,
                                                         const FloatsAt& at) {
  const float* q = base + 16 * (v + at.vector);
  return _mm512_permutex2var_ps(_mm512_loadu_ps(q), at.lanes, _mm512_loadu_ps(q + 16));
}

// p̂ of vector v of the span (from the span's counts), stored at level 0 and returned; beyond the
// spoke's ends 0 (there are no training cells there).
struct PowerTables {
  const std::uint8_t* counts;  // of the span's first cell
  float* level0;
  int first_cell;  // the span's first cell in the spoke
  __m512 high, low;
  __m512i lane, spoke_cells;
};

__attribute__((target("avx512f"))) inline __m512 powers_of_vector(const PowerTables& q, int v) {
  const __m512i cw =
      _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q.counts + 16 * v)));
  const __m512i cell = _mm512_add_epi32(_mm512_set1_epi32(q.first_cell + 16 * v), q.lane);
  const __mmask16 inside = _mm512_cmplt_epu32_mask(cell, q.spoke_cells);
  const __m512 x =
      _mm512_maskz_mul_ps(inside, _mm512_permutexvar_ps(_mm512_srli_epi32(cw, 4), q.high),
                          _mm512_permutexvar_ps(cw, q.low));
  _mm512_storeu_ps(q.level0 + 16 * v, x);
  return x;
}

}  // namespace

// The sum screen with AVX-512, 16 cells a vector, p̂ from two 16-entry tables; the window sums
// level by level as in window_sums, with whole-vector loads only.
__attribute__((target("avx512f,avx2"))) void CfarScreen::mark_sums_avx512() {
  const std::uint8_t* c = counts();
  const int blocks = static_cast<int>(bits_.size());
  const int g = g_, t = t_, first = first_, k0 = first - g - t;  // k0: index 0 of the sums
  int top = 1, levels = 0;
  while (2 * top <= t) {
    top *= 2;
    ++levels;
  }
  // Vectors of window sums the test reads (the last one through a permute's second vector),
  // and of level 0, with room for every level's reach beyond (one vector each, two for 32
  // cells) and the combination's for t's other bits (reading up to t − 1 cells on).
  const int sum_vectors = (32 * blocks + 2 * g + t + 1 + 15) / 16 + 1;
  const int vectors0 = sum_vectors + levels + (levels >= 6 ? 1 : 0) + (t - 1) / 16 + 1;
  const int stride = level_stride(16 * vectors0 + 16);
  float* level0 = aligned_sums(static_cast<std::size_t>(stride) * (levels + 2));
  const __m512 high = _mm512_loadu_ps(table_high_.data()), low = _mm512_loadu_ps(table_low_.data());
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i spoke_cells = _mm512_set1_epi32(cells_);
  const PowerTables tables{c + k0, level0, k0, high, low, lane, spoke_cells};
  if (t == 16) {
    // The usual window: the levels of 2, 4, 8 and 16 cells in registers as p̂ comes, vector u
    // of each level from vectors u and u + 1 of the one below (the same sums as level by level,
    // one vector later each).
    float* whole = level0 + static_cast<std::size_t>(stride) * levels;
    __m512 x = powers_of_vector(tables, 0), s2 = x, s4 = x, s8 = x;  // sums of 2, 4, 8 cells
    for (int u = 1; u < vectors0; ++u) {
      const __m512 x_next = powers_of_vector(tables, u);
      const __m512 s2_next = _mm512_add_ps(x, floats_on<1>(x, x_next));  // vector u − 1
      x = x_next;
      if (u >= 2) {
        const __m512 s4_next = _mm512_add_ps(s2, floats_on<2>(s2, s2_next));  // u − 2
        if (u >= 3) {
          const __m512 s8_next = _mm512_add_ps(s4, floats_on<4>(s4, s4_next));  // u − 3
          if (u >= 4)  // the sums of 16 cells, vector u − 4
            _mm512_storeu_ps(whole + 16 * (u - 4), _mm512_add_ps(s8, floats_on<8>(s8, s8_next)));
          s8 = s8_next;
        }
        s4 = s4_next;
      }
      s2 = s2_next;
    }
  } else {
    for (int v = 0; v < vectors0; ++v) powers_of_vector(tables, v);
    int vectors = vectors0;
    for (int j = 1; j <= levels; ++j) {
      const float* below = level0 + static_cast<std::size_t>(stride) * (j - 1);
      float* next = level0 + static_cast<std::size_t>(stride) * j;
      vectors -= j == 6 ? 2 : 1;  // a level is right where the one below is, its width on
      switch (j) {
        case 1:
          add_floats_on<1>(below, next, vectors);
          break;
        case 2:
          add_floats_on<2>(below, next, vectors);
          break;
        case 3:
          add_floats_on<4>(below, next, vectors);
          break;
        case 4:
          add_floats_on<8>(below, next, vectors);
          break;
        case 5:
          add_floats_on<16>(below, next, vectors);
          break;
        default:
          add_floats_on<32>(below, next, vectors);
          break;
      }
    }
  }
  const float* sums = level0 + static_cast<std::size_t>(stride) * levels;
  if (top != t) {  // t's other bits, each level on from where the ones before end
    float* out = level0 + static_cast<std::size_t>(stride) * (levels + 1);
    for (int v = 0; v < sum_vectors; ++v) {
      __m512 sum = _mm512_loadu_ps(sums + 16 * v);
      for (int j = levels - 1, offset = top; j >= 0; --j) {
        if (((t >> j) & 1) == 0) continue;
        sum = _mm512_add_ps(
            sum, load_at(level0 + static_cast<std::size_t>(stride) * j, v, floats_at(offset)));
        offset += 1 << j;
      }
      _mm512_storeu_ps(out + 16 * v, sum);
    }
    sums = out;
  }
  const FloatsAt lag = floats_at(2 * g + t + 1), own = floats_at(g + t);
  const float* factors = cell_factors() + first;
  const std::uint8_t* cells = c + first;
  const __m512i below = _mm512_set1_epi32(min_count_ - 1);
  std::uint32_t* words = bits_.data();
  for (int m = 0; m < blocks; ++m) {
    std::uint32_t word = 0;
    for (int q = 0; q < 2; ++q) {
      const int v = 2 * m + q;
      const __m512 sum = _mm512_add_ps(_mm512_loadu_ps(sums + 16 * v), load_at(sums, v, lag));
      const __mmask16 above =
          _mm512_cmp_ps_mask(load_at(level0, v, own),
                             _mm512_mul_ps(_mm512_loadu_ps(factors + 16 * v), sum), _CMP_GT_OQ);
      const __m512i cw =
          _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(cells + 16 * v)));
      word |= static_cast<std::uint32_t>(_mm512_mask_cmpgt_epi32_mask(above, cw, below))
              << (16 * q);
    }
    words[m] = word;
  }
}

void CfarScreen::mark_sse2() {
  const std::uint8_t* c = counts();
  const int blocks = static_cast<int>(bits_.size());
  const int k0 = first_ - g_ - t_, k1 = first_ + 32 * blocks + g_ + t_ + 1;
  if (prefix_.size() < static_cast<std::size_t>(k1 - k0) + 1 + 16)
    prefix_.resize(static_cast<std::size_t>(k1 - k0) + 1 + 16);
  std::uint16_t* p = prefix_.data() - k0;
  p[k0] = 0;
  const __m128i zero = _mm_setzero_si128();
  __m128i carry = zero;
  for (int k = k0; k < k1; k += 8) {
    __m128i x = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(c + k)), zero);
    x = _mm_add_epi16(x, _mm_slli_si128(x, 2));
    x = _mm_add_epi16(x, _mm_slli_si128(x, 4));
    x = _mm_add_epi16(x, _mm_slli_si128(x, 8));
    const __m128i high = _mm_shufflehi_epi16(x, 0xFF);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + k + 1), _mm_add_epi16(x, carry));
    carry = _mm_add_epi16(carry, _mm_unpackhi_epi64(high, high));
  }
  const __m128i inner_n = _mm_set1_epi16(static_cast<std::int16_t>(2 * t_));
  const __m128i inner_bound = _mm_set1_epi16(inner_bound_);
  const __m128i need_floor = _mm_set1_epi16(need_floor_);
  const __m128i min_byte = _mm_set1_epi8(static_cast<char>(min_count_));
  const __m128i t_vec = _mm_set1_epi16(static_cast<short>(t_));
  const __m128i lane = _mm_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7);
  for (int m = 0; m < blocks; ++m) {
    const int i = first_ + 32 * m;
    std::uint32_t candidates = 0;
    for (int q = 0; q < 2; ++q) {
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(c + i + 16 * q));
      candidates |= static_cast<std::uint32_t>(
                        _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(bytes, min_byte), bytes)))
                    << (16 * q);
    }
    if (candidates == 0) continue;
    const bool edge = i < g_ + t_ || i + 31 + g_ + t_ >= cells_;
    std::uint32_t passed = 0;
    for (int q = 0; q < 2; ++q) {
      __m128i pass[2];
      for (int h = 0; h < 2; ++h) {
        const int b = i + 16 * q + 8 * h;
        const __m128i sum =
            _mm_add_epi16(_mm_sub_epi16(load8(p + b - g_), load8(p + b - g_ - t_)),
                          _mm_sub_epi16(load8(p + b + g_ + 1 + t_), load8(p + b + g_ + 1)));
        const __m128i cw =
            _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(c + b)), zero);
        __m128i n = inner_n, bound = inner_bound;
        if (edge) {
          const __m128i lead = _mm_adds_epi16(_mm_set1_epi16(clamp_index(b - g_)), lane);
          const __m128i lag =
              _mm_subs_epi16(_mm_set1_epi16(clamp_index(cells_ - b - g_ - 1)), lane);
          n = _mm_add_epi16(_mm_min_epi16(_mm_max_epi16(lead, zero), t_vec),
                            _mm_min_epi16(_mm_max_epi16(lag, zero), t_vec));
          bound = _mm_mullo_epi16(n, need_floor);
        }
        pass[h] = _mm_cmpgt_epi16(_mm_sub_epi16(_mm_mullo_epi16(cw, n), sum), bound);
      }
      passed |= static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_packs_epi16(pass[0], pass[1])))
                << (16 * q);
    }
    bits_[static_cast<std::size_t>(m)] = candidates & passed;
  }
}

#endif

}  // namespace vw::radar

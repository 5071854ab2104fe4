#include "radar/cfar_screen.h"

#include <algorithm>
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
  set_up_sum_screen(power_of_count, alpha);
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
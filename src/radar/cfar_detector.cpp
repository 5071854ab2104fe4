#include "radar/cfar_detector.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__x86_64__)
// GCC 12 takes the AVX-512 intrinsics' undefined pass-through operands for uninitialised reads.
#if !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>
#if !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#define VW_CFAR_AVX512 __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl")))
#endif

namespace vw::radar {

namespace {

// Powers are summed as integers in units of 2⁻²³ (every power of a count is a float ≥ 1, so a
// whole multiple of that unit): such sums are exact in any order, and equal to the running sum
// in doubles as long as that one never rounds, i.e. while the whole span stays below 2⁵³ units.
constexpr int kFixedBits = 23;
constexpr std::int64_t kExactLimit = std::int64_t{1} << 53;
constexpr double kUnit = 0x1p-23;  // 2^-kFixedBits: scaling by it is exact

}  // namespace

namespace {

// The screen's threshold in counts: that of the CFAR less a slack of a hundredth of a count (the
// power table's rounding is 10⁻⁶ of a dB). Without a usable log law no cell is screened (−∞).
double screen_counts(const CfarSettings& settings, double counts_per_db) {
  const double in_counts = settings.threshold_db * counts_per_db;
  return counts_per_db > 0 && std::isfinite(in_counts) ? in_counts - 0.01
                                                       : -std::numeric_limits<double>::infinity();
}

// The lowest count whose power exceeds α × the power of count 0 (levels when none does).
int lowest_detectable_count(const std::vector<float>& power_of_count, double alpha) {
  int min_count = static_cast<int>(power_of_count.size());
  for (int c = min_count - 1; c >= 0; --c)
    if (power_of_count[static_cast<std::size_t>(c)] > alpha * power_of_count[0]) min_count = c;
  return min_count;
}

std::vector<float> powers_of_counts(double counts_per_db, int video_bits) {
  std::vector<float> power(static_cast<std::size_t>(1) << video_bits);
  for (std::size_t c = 0; c < power.size(); ++c)
    power[c] = static_cast<float>(std::pow(10.0, static_cast<double>(c) / counts_per_db / 10.0));
  return power;
}

}  // namespace

CfarDetector::CfarDetector(const CfarSettings& settings, double counts_per_db, int video_bits,
                           SimdLevel level)
    : s_(settings),
      level_(level),
      alpha_(std::pow(10.0, settings.threshold_db / 10.0)),
      power_of_count_(powers_of_counts(counts_per_db, video_bits)),
      screen_(settings.guard_cells, settings.training_cells,
              lowest_detectable_count(power_of_count_, alpha_),
              screen_counts(settings, counts_per_db), power_of_count_, alpha_, level) {
  const int levels = 1 << video_bits;
  min_count_ = lowest_detectable_count(power_of_count_, alpha_);
  fixed_of_count_.resize(static_cast<std::size_t>(levels));
  exact_sums_ = true;
  for (int c = 0; c < levels; ++c) {
    const double scaled =
        std::ldexp(static_cast<double>(power_of_count_[static_cast<std::size_t>(c)]), kFixedBits);
    exact_sums_ = exact_sums_ && scaled >= 1.0 && scaled == std::floor(scaled) &&
                  scaled < static_cast<double>(kExactLimit);
    fixed_of_count_[static_cast<std::size_t>(c)] =
        exact_sums_ ? static_cast<std::int64_t>(scaled) : 0;
  }
  max_fixed_ = exact_sums_ ? fixed_of_count_.back() : 0;
  power_table_ = power_of_count_;
  power_table_.resize(256, 0.0f);
}

void CfarDetector::detect(const std::uint8_t* spoke, int cells, std::vector<CellDetection>& out,
                          std::span<const CellRun> blanked) {
  // Only cells at least α above the weakest possible mean (count 0) can be detected: the first
  // and last of them bound the span whose powers matter.
  if (min_count_ >= static_cast<int>(power_of_count_.size()) || cells <= 0) return;
  if (!screen_.load(spoke, cells, blanked)) return;
  const std::uint8_t* counts = screen_.counts();  // the same counts, zero padded
  const int first = screen_.first(), last = screen_.last();
  const int g = s_.guard_cells, t = s_.training_cells;
  const int span0 = std::max(0, first - g - t), span1 = std::min(cells, last + g + t + 1);
  // Exact integer sums whenever the double running sum over [span0, span1) cannot have rounded
  // (a bound from the span's largest count, else its exact total); otherwise that running sum.
  bool exact = exact_sums_;
  if (exact && span1 - span0 >= kExactLimit / max_fixed_) {
    std::int64_t total = 0;
    for (int k = span0; k < span1 && total < kExactLimit; ++k) total += fixed_of_count_[counts[k]];
    exact = total < kExactLimit;
  }
  if (!exact) {
    detect_summing_doubles(counts, cells, first, last, span0, span1, out);
    return;
  }
  // The count screen (radar/cfar_screen.h) first; the cells that pass get their training sums
  // exactly, as integers in units of 2⁻²³, from prefix sums over the union of their windows only
  // (a difference is taken within one stretch, whose base is arbitrary).
  screen_.mark();
#if defined(VW_CFAR_AVX512)
  if (level_ == SimdLevel::kAvx512) return detect_exact_avx512(counts, cells, out);
#endif
  const std::vector<std::uint32_t>& bits = screen_.block_bits();
  fixed_prefix_.resize(static_cast<std::size_t>(cells) + 1);
  std::int64_t* prefix = fixed_prefix_.data();
  int covered = -1;  // prefix[] is valid from the current stretch's start up to here
  for (std::size_t m = 0; m < bits.size(); ++m) {
    for (std::uint32_t word = bits[m]; word != 0; word &= word - 1) {
      const int i = first + 32 * static_cast<int>(m) + std::countr_zero(word);
      const int lead0 = std::max(0, i - g - t), lead1 = std::max(0, i - g);
      const int lag0 = std::min(cells, i + g + 1), lag1 = std::min(cells, i + g + 1 + t);
      const int n = (lead1 - lead0) + (lag1 - lag0);
      int k = covered;
      if (lead0 > covered) {  // a new stretch
        prefix[lead0] = 0;
        k = lead0;
      }
      for (; k < lag1; ++k) prefix[k + 1] = prefix[k] + fixed_of_count_[counts[k]];
      covered = std::max(covered, lag1);
      const std::int64_t sum = (prefix[lead1] - prefix[lead0]) + (prefix[lag1] - prefix[lag0]);
      const double mean = static_cast<double>(sum) * kUnit / n;
      const float p = power_of_count_[counts[i]];
      if (p > alpha_ * mean) out.push_back({i, p, static_cast<float>(10.0 * std::log10(p / mean))});
    }
  }
}

void CfarDetector::detect_summing_doubles(const std::uint8_t* counts, int cells, int first,
                                          int last, int span0, int span1,
                                          std::vector<CellDetection>& out) {
  const int g = s_.guard_cells, t = s_.training_cells;
  const auto n = static_cast<std::size_t>(span1 - span0);
  power_.resize(n);
  prefix_.resize(n + 1);
  prefix_[0] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    power_[i] = power_of_count_[counts[static_cast<std::size_t>(span0) + i]];
    prefix_[i + 1] = prefix_[i] + power_[i];
  }
  auto sum = [&](int a, int b) {  // cells [a, b), absolute
    return prefix_[static_cast<std::size_t>(b - span0)] -
           prefix_[static_cast<std::size_t>(a - span0)];
  };
  for (int i = first; i <= last; ++i) {
    if (counts[i] < min_count_) continue;
    const int lead0 = std::max(0, i - g - t), lead1 = std::max(0, i - g);
    const int lag0 = std::min(cells, i + g + 1), lag1 = std::min(cells, i + g + 1 + t);
    const int count = (lead1 - lead0) + (lag1 - lag0);
    if (count == 0) continue;
    const double mean = (sum(lead0, lead1) + sum(lag0, lag1)) / count;
    const float p = power_[static_cast<std::size_t>(i - span0)];
    if (p > alpha_ * mean) out.push_back({i, p, static_cast<float>(10.0 * std::log10(p / mean))});
  }
}

#if defined(VW_CFAR_AVX512)

namespace {

// The powers of 16 counts from the table of 256 held in 16 registers: 32 entries a permute, the
// one of each lane's group of 32 blended in.
VW_CFAR_AVX512 inline __m512 powers_of(const __m512 (&table)[16], __m512i counts) {
  const __m512i group = _mm512_srli_epi32(counts, 5);
  __m512 p = _mm512_permutex2var_ps(table[0], counts, table[1]);
  for (int q = 1; q < 8; ++q)
    p = _mm512_mask_blend_ps(_mm512_cmpeq_epi32_mask(group, _mm512_set1_epi32(q)), p,
                             _mm512_permutex2var_ps(table[2 * q], counts, table[2 * q + 1]));
  return p;
}

// The training sum of a cell whose windows are whole (t cells from lead and from lag): its 2t
// powers as doubles, exact in any order.
VW_CFAR_AVX512 double whole_window_sum(const __m512 (&table)[16], const std::uint8_t* lead,
                                       const std::uint8_t* lag, int t) {
  __m512d low = _mm512_setzero_pd(), high = _mm512_setzero_pd();
  for (const std::uint8_t* w : {lead, lag}) {
    for (int q = 0; q < t; q += 16) {
      const auto lanes = static_cast<__mmask16>(t - q >= 16 ? 0xFFFFu : (1u << (t - q)) - 1u);
      const __m512i cw = _mm512_maskz_cvtepu8_epi32(
          lanes, _mm_loadu_si128(reinterpret_cast<const __m128i*>(w + q)));
      const __m512 p = _mm512_maskz_mov_ps(lanes, powers_of(table, cw));
      low = _mm512_add_pd(low, _mm512_cvtps_pd(_mm512_castps512_ps256(p)));
      high = _mm512_add_pd(high, _mm512_cvtps_pd(_mm512_extractf32x8_ps(p, 1)));
    }
  }
  return _mm512_reduce_add_pd(_mm512_add_pd(low, high));
}

}  // namespace

VW_CFAR_AVX512 void CfarDetector::detect_exact_avx512(const std::uint8_t* counts, int cells,
                                                      std::vector<CellDetection>& out) {
  const int g = s_.guard_cells, t = s_.training_cells;
  const int first = screen_.first();
  __m512 table[16];
  for (int k = 0; k < 16; ++k) table[k] = _mm512_loadu_ps(power_table_.data() + 16 * k);
  const std::vector<std::uint32_t>& bits = screen_.block_bits();
  if (kept_.size() < 32 * bits.size()) kept_.resize(32 * bits.size());
  KeptCell* kept = kept_.data();
  std::size_t found = 0;
  for (std::size_t m = 0; m < bits.size(); ++m) {
    for (std::uint32_t word = bits[m]; word != 0; word &= word - 1) {
      const int i = first + 32 * static_cast<int>(m) + std::countr_zero(word);
      const int lead0 = std::max(0, i - g - t), lead1 = std::max(0, i - g);
      const int lag0 = std::min(cells, i + g + 1), lag1 = std::min(cells, i + g + 1 + t);
      const int n = (lead1 - lead0) + (lag1 - lag0);
      double sum = 0;
      if (n == 2 * t) {
        sum = whole_window_sum(table, counts + i - g - t, counts + i + g + 1, t);
      } else {  // near an end of the spoke
        for (int k = lead0; k < lead1; ++k) sum += power_of_count_[counts[k]];
        for (int k = lag0; k < lag1; ++k) sum += power_of_count_[counts[k]];
      }
      const double mean = sum / n;
      const float p = power_of_count_[counts[i]];
      // Kept without a branch (about half the cells are detected, as if at random); their
      // logs after.
      kept[found] = {i, mean};
      found += static_cast<std::size_t>(p > alpha_ * mean);
    }
  }
  for (std::size_t k = 0; k < found; ++k) {
    const float p = power_of_count_[counts[kept[k].cell]];
    out.push_back({kept[k].cell, p, static_cast<float>(10.0 * std::log10(p / kept[k].mean))});
  }
}

#endif

}  // namespace vw::radar

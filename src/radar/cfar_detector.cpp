#include "radar/cfar_detector.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace vw::radar {

namespace {

// Powers are summed as integers in units of 2⁻²³ (every power of a count is a float ≥ 1, so a
// whole multiple of that unit): such sums are exact in any order, and equal to the running sum
// in doubles as long as that one never rounds, i.e. while the whole span stays below 2⁵³ units.
constexpr int kFixedBits = 23;
constexpr std::int64_t kExactLimit = std::int64_t{1} << 53;
constexpr double kUnit = 0x1p-23;  // 2^-kFixedBits: scaling by it is exact

}  // namespace

CfarDetector::CfarDetector(const CfarSettings& settings, double counts_per_db, int video_bits)
    : s_(settings), alpha_(std::pow(10.0, settings.threshold_db / 10.0)) {
  const int levels = 1 << video_bits;
  power_of_count_.resize(static_cast<std::size_t>(levels));
  for (int c = 0; c < levels; ++c)
    power_of_count_[static_cast<std::size_t>(c)] =
        static_cast<float>(std::pow(10.0, c / counts_per_db / 10.0));
  min_count_ = levels;
  for (int c = levels - 1; c >= 0; --c)
    if (power_of_count_[static_cast<std::size_t>(c)] > alpha_ * power_of_count_[0]) min_count_ = c;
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
  // The screen of detect(): the threshold in counts, less a slack of a hundredth of a count
  // (the power table's rounding is 10⁻⁶ of a dB). Without a usable log law no cell is screened.
  const double in_counts = settings.threshold_db * counts_per_db;
  screen_counts_ = counts_per_db > 0 && std::isfinite(in_counts)
                       ? in_counts - 0.01
                       : -std::numeric_limits<double>::infinity();
}

void CfarDetector::detect(const std::uint8_t* counts, int cells, std::vector<CellDetection>& out) {
  // Only cells at least α above the weakest possible mean (count 0) can be detected: the first
  // and last of them bound the span whose powers matter (a byte scan by blocks).
  if (min_count_ >= static_cast<int>(power_of_count_.size()) || cells <= 0) return;
  const auto threshold = static_cast<std::uint8_t>(min_count_);
  constexpr int kBlock = 32;
  auto block_has_candidate = [&](int b0, int b1) {
    std::uint8_t largest = 0;
    for (int k = b0; k < b1; ++k) largest = std::max(largest, counts[k]);  // vectorises
    return largest >= threshold;
  };
  int first = -1, last = -1;
  for (int b0 = 0; b0 < cells && first < 0; b0 += kBlock) {
    const int b1 = std::min(cells, b0 + kBlock);
    if (!block_has_candidate(b0, b1)) continue;
    for (int k = b0; k < b1 && first < 0; ++k)
      if (counts[k] >= threshold) first = k;
  }
  if (first < 0) return;
  for (int b1 = cells; b1 > first && last < 0; b1 -= kBlock) {
    const int b0 = std::max(first, b1 - kBlock);
    if (!block_has_candidate(b0, b1)) continue;
    for (int k = b1 - 1; k >= b0 && last < 0; --k)
      if (counts[k] >= threshold) last = k;
  }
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
  // A cheap necessary condition first, on the counts themselves (the log of the powers): the
  // mean of the training powers is at least their geometric mean, so a detected cell's count
  // exceeds the mean count of its training cells by the threshold in counts (less a slack far
  // above the rounding of the power table). Integer sums of bytes: exact, and the loop over
  // the cells away from the spoke's ends vectorises.
  count_prefix_.resize(static_cast<std::size_t>(cells) + 1);
  std::int32_t* cp = count_prefix_.data();
  cp[span0] = 0;
  for (int k = span0; k < span1; ++k) cp[k + 1] = cp[k] + counts[k];
  flags_.assign(static_cast<std::size_t>(cells), 0);
  std::uint8_t* flag = flags_.data();
  const double need_per_cell = screen_counts_;  // −∞: no screen, every cell is tested
  auto windows = [&](int i, int& lead0, int& lead1, int& lag0, int& lag1) {
    lead0 = std::max(0, i - g - t);
    lead1 = std::max(0, i - g);
    lag0 = std::min(cells, i + g + 1);
    lag1 = std::min(cells, i + g + 1 + t);
    return (lead1 - lead0) + (lag1 - lag0);
  };
  auto screen_one = [&](int i) {
    int lead0 = 0, lead1 = 0, lag0 = 0, lag1 = 0;
    const int n = windows(i, lead0, lead1, lag0, lag1);
    if (n == 0) return;
    const std::int32_t rest = (cp[lead1] - cp[lead0]) + (cp[lag1] - cp[lag0]);
    flag[i] = static_cast<double>(counts[i] * n - rest) > need_per_cell * n;
  };
  const int inner0 = std::max(first, g + t), inner1 = std::min(last + 1, cells - g - t);
  for (int i = first; i < std::min(inner0, last + 1); ++i) screen_one(i);
  if (inner0 < inner1) {
    const int n = 2 * t;
    // lhs > need·n ⟺ lhs > ⌊need·n⌋ for an integer lhs (need is finite here, or −∞: all pass).
    const double bound = std::floor(need_per_cell * n);
    const std::int32_t k_bound =
        bound < -1e9 ? std::numeric_limits<std::int32_t>::min() : static_cast<std::int32_t>(bound);
    const std::int32_t* lead_hi = cp - g;
    const std::int32_t* lead_lo = cp - g - t;
    const std::int32_t* lag_lo = cp + g + 1;
    const std::int32_t* lag_hi = cp + g + 1 + t;
    for (int i = inner0; i < inner1; ++i) {
      const std::int32_t rest = (lead_hi[i] - lead_lo[i]) + (lag_hi[i] - lag_lo[i]);
      flag[i] =
          static_cast<std::uint8_t>(static_cast<std::int32_t>(counts[i]) * n - rest > k_bound);
    }
  }
  for (int i = std::max(inner1, std::max(first, inner0)); i <= last; ++i) screen_one(i);
  // The cells that pass: their training sums exactly, as integers in units of 2⁻²³, from prefix
  // sums over the union of their windows only (a difference is taken within one stretch,
  // whose base is arbitrary).
  fixed_prefix_.resize(static_cast<std::size_t>(cells) + 1);
  std::int64_t* prefix = fixed_prefix_.data();
  int covered = -1;  // prefix[] is valid from the current stretch's start up to here
  for (int b0 = first; b0 <= last; b0 += 8) {
    const int b1 = std::min(last + 1, b0 + 8);
    std::uint64_t word = 0;
    if (b1 - b0 == 8) {
      std::memcpy(&word, flag + b0, sizeof word);
    } else {
      for (int k = b0; k < b1; ++k) word |= flag[k];
    }
    if (word == 0) continue;
    for (int i = b0; i < b1; ++i) {
      if (!flag[i] || counts[i] < threshold) continue;
      int lead0 = 0, lead1 = 0, lag0 = 0, lag1 = 0;
      const int n = windows(i, lead0, lead1, lag0, lag1);
      if (n == 0) continue;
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

}  // namespace vw::radar

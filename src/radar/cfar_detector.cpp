#include "radar/cfar_detector.h"

#include <algorithm>
#include <bit>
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

float ratio_db(double ratio) { return static_cast<float>(10.0 * std::log10(ratio)); }

void PeakRatio::add(double ratio) {
  constexpr double kNear = 1.0 - 1e-9;
  if (ratio > ratio_) {
    if (ratio_ >= ratio * kNear) near_db_ = std::max(near_db_, ratio_db(ratio_));
    ratio_ = ratio;
  } else if (ratio != ratio_ && ratio >= ratio_ * kNear) {
    near_db_ = std::max(near_db_, ratio_db(ratio));
  }
}

void PeakRatio::add(const PeakRatio& other) {
  if (other.ratio_ > 0) add(other.ratio_);
  near_db_ = std::max(near_db_, other.near_db_);
}

float PeakRatio::db(float floor_db) const {
  if (ratio_ <= 0) return floor_db;
  return std::max(floor_db, std::max(near_db_, ratio_db(ratio_)));
}

CfarDetector::CfarDetector(const CfarSettings& settings, double counts_per_db, int video_bits,
                           SimdLevel level)
    : s_(settings),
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
  const std::vector<std::uint32_t>& bits = screen_.block_bits();
  fixed_prefix_.resize(static_cast<std::size_t>(cells) + 1);
  std::int64_t* prefix = fixed_prefix_.data();
  int covered = -1;  // prefix[] is valid from the current stretch's start up to here
  if (kept_.size() < 32 * bits.size()) kept_.resize(32 * bits.size());
  CellDetection* kept = kept_.data();
  std::size_t found = 0;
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
      // Written every time and kept when detected, without a branch: about half the screened
      // cells are detected, as if at random.
      kept[found] = {i, p, p / mean};
      found += static_cast<std::size_t>(p > alpha_ * mean);
    }
  }
  out.insert(out.end(), kept, kept + found);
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
    if (p > alpha_ * mean) out.push_back({i, p, p / mean});
  }
}

}  // namespace vw::radar

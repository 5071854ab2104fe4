#include "radar/cfar_detector.h"

#include <algorithm>
#include <cmath>

namespace vw::radar {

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
}

void CfarDetector::detect(const std::uint8_t* counts, int cells, std::vector<CellDetection>& out) {
  // Only cells at least α above the weakest possible mean (count 0) can be detected: find the
  // first and last of them with a byte scan, and sum powers only over the span they need.
  int first = -1, last = -1;
  for (int i = 0; i < cells; ++i) {
    if (counts[i] >= min_count_) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0) return;
  const int g = s_.guard_cells, t = s_.training_cells;
  const int span0 = std::max(0, first - g - t), span1 = std::min(cells, last + g + t + 1);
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

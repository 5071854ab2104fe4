#include "radar/arpa_target_numbers.h"

namespace vw::radar {

ArpaTargetNumbers::ArpaTargetNumbers() {
  for (int n = kFirst; n <= kLast; ++n) free_.push_back(n);
}

std::optional<int> ArpaTargetNumbers::number_of(int track) {
  if (const auto it = numbers_.find(track); it != numbers_.end()) return it->second;
  if (free_.empty()) {
    ++refused_;
    return std::nullopt;
  }
  const int n = free_.front();
  free_.pop_front();
  numbers_.emplace(track, n);
  return n;
}

std::optional<int> ArpaTargetNumbers::held_by(int track) const {
  if (const auto it = numbers_.find(track); it != numbers_.end()) return it->second;
  return std::nullopt;
}

void ArpaTargetNumbers::release(int track) {
  const auto it = numbers_.find(track);
  if (it == numbers_.end()) return;
  free_.push_back(it->second);
  numbers_.erase(it);
}

}  // namespace vw::radar

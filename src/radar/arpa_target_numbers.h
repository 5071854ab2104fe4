#pragma once
// TTM/TLL target numbers of a radar's tracks (docs/radar-processing.md §5). IEC 61162-1 gives
// the target number two digits (00–99); we hand out 1–99, as ARPA displays number their targets
// (00 is left unused: some receivers read it as "no target"). A live track keeps its number;
// a deleted track's number goes to the back of the free queue, so it is reused only after every
// number freed before it: a receiver sees the lost report (status L) of the old target long
// before a new one takes the number. With 99 tracks numbered, further tracks get none and are
// not sent as TTM/TLL until a number is free (counted).
#include <cstdint>
#include <deque>
#include <map>
#include <optional>

namespace vw::radar {

class ArpaTargetNumbers {
 public:
  static constexpr int kFirst = 1, kLast = 99;
  ArpaTargetNumbers();
  // The number of live track `track` (given on its first call while one is free), or none.
  std::optional<int> number_of(int track);
  // The number track `track` holds, without giving it one (its lost report).
  std::optional<int> held_by(int track) const;
  // The track was deleted: its number (if any) returns to the back of the free queue.
  void release(int track);
  std::uint64_t refused() const { return refused_; }  // calls that found no free number

 private:
  std::map<int, int> numbers_;  // track number → TTM number
  std::deque<int> free_;
  std::uint64_t refused_ = 0;
};

}  // namespace vw::radar

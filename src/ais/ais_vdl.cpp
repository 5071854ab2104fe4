#include "ais/ais_vdl.h"

#include <algorithm>

namespace vw::ais {

ReservationTable::ReservationTable()
    : a_(kHorizonSlots),
      b_(kHorizonSlots),
      owner_slot_a_(kHorizonSlots, -1),
      owner_slot_b_(kHorizonSlots, -1) {}

void ReservationTable::reserve(std::int64_t slot, int channel, int station) {
  const auto k = static_cast<std::size_t>(slot % kHorizonSlots);
  auto& owner = channel == 0 ? owner_slot_a_ : owner_slot_b_;
  auto& entry = ring(channel)[k];
  if (owner[k] != slot) {  // a stale entry from an earlier turn of the ring
    entry.clear();
    owner[k] = slot;
  }
  entry.push_back(station);
}

const std::vector<int>& ReservationTable::at(std::int64_t slot, int channel) const {
  static const std::vector<int> kNone;
  const auto k = static_cast<std::size_t>(slot % kHorizonSlots);
  const auto& owner = channel == 0 ? owner_slot_a_ : owner_slot_b_;
  if (owner[k] != slot) return kNone;
  return (channel == 0 ? a_ : b_)[k];
}

void ReservationTable::advance_to(std::int64_t slot) {
  // Entries are tagged with their absolute slot, so stale ones are ignored by at(); clearing
  // here only keeps memory bounded.
  if (cleared_to_ < 0) cleared_to_ = slot;
  for (std::int64_t s = cleared_to_; s < slot && s < cleared_to_ + kHorizonSlots; ++s) {
    const auto k = static_cast<std::size_t>(s % kHorizonSlots);
    if (owner_slot_a_[k] == s) a_[k].clear(), owner_slot_a_[k] = -1;
    if (owner_slot_b_[k] == s) b_[k].clear(), owner_slot_b_[k] = -1;
  }
  cleared_to_ = std::max(cleared_to_, slot);
}

double reception_range_m(double tx_height_m, const ReceiverSite& rx) {
  return std::min(rx.max_range_m, radio_horizon_m(tx_height_m, rx.antenna_height_m));
}

std::vector<std::size_t> receive(const std::vector<AirTransmission>& burst, std::size_t first,
                                 std::size_t last, const ReceiverSite& rx,
                                 std::optional<double> capture_ratio_db,
                                 ReceptionCounters& counters) {
  std::vector<std::size_t> out;
  auto level_dbm = [&](const AirTransmission& t, bool& audible) {
    const double d = std::hypot(t.x_m - rx.x_m, t.y_m - rx.y_m);
    audible = d <= reception_range_m(t.antenna_height_m, rx) && t.station != rx.own_station;
    return t.power_dbm - 20.0 * std::log10(std::max(d, 1.0));
  };
  for (std::size_t i = first; i < last; ++i) {
    const AirTransmission& t = burst[i];
    if (t.station == rx.own_station) continue;
    bool audible = false;
    const double wanted = level_dbm(t, audible);
    if (!audible) {
      ++counters.out_of_range;
      continue;
    }
    bool lost = false, overlapped = false;
    // burst is ordered by slot; no message is longer than 3 slots.
    std::size_t j = i;
    while (j > 0 && burst[j - 1].slot + 3 > t.slot) --j;
    for (; j < burst.size() && burst[j].slot < t.slot + t.length_slots && !lost; ++j) {
      const AirTransmission& o = burst[j];
      if (j == i || o.channel != t.channel || o.slot + o.length_slots <= t.slot) continue;
      bool o_audible = false;
      const double other = level_dbm(o, o_audible);
      if (!o_audible) continue;
      overlapped = true;
      if (!capture_ratio_db || wanted - other < *capture_ratio_db) lost = true;
    }
    if (lost) {
      ++counters.lost_collision;
      continue;
    }
    if (overlapped) ++counters.captured;
    ++counters.received;
    out.push_back(i);
  }
  return out;
}

}  // namespace vw::ais

#pragma once
// The AIS VHF data link (ITU-R M.1371-5 Annex 2), simplified: time is cut into slots of
// 60/2250 s aligned to the UTC minute, on two channels (A = 87B, 161.975 MHz; B = 88B,
// 162.025 MHz). Stations reserve future slots in a shared table; a station sees only the
// reservations of stations it can hear. A receiver decodes a transmission when the sender is
// within range and no other audible transmission overlaps it on the same channel — or the
// wanted signal is at least the capture ratio stronger than every overlapping one
// (free-space loss, 20·log10 d). docs/ais.md describes the model and what it leaves out.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vw::ais {

inline constexpr int kSlotsPerFrame = 2250;
inline constexpr double kSlot_s = 60.0 / kSlotsPerFrame;

// Absolute slot index (slots since the Unix epoch; slot mod 2250 = slot number in the frame).
// 37.5 slots per second is exact in binary, so whole and half seconds map to exact slots.
inline constexpr double kSlotsPerSecond = kSlotsPerFrame / 60.0;
inline std::int64_t slot_at(double utc_s) {
  return static_cast<std::int64_t>(std::floor(utc_s * kSlotsPerSecond + 1e-6));
}
// The first slot that starts at or after utc_s (a step's slots start at or after its time, so
// every report goes out after its fix).
inline std::int64_t first_slot_from(double utc_s) {
  return static_cast<std::int64_t>(std::ceil(utc_s * kSlotsPerSecond - 1e-6));
}
inline double slot_start_utc_s(std::int64_t slot) {
  return static_cast<double>(slot) / kSlotsPerSecond;
}
inline int slot_number(std::int64_t slot) { return static_cast<int>(slot % kSlotsPerFrame); }

inline char channel_letter(int channel) { return channel == 0 ? 'A' : 'B'; }

// Radio horizon between two antennas (heights above the water in metres):
// d ≈ 4.12 (√h1 + √h2) km, the standard-atmosphere (k = 4/3) line of sight.
inline double antenna_height_root(double h_m) { return std::sqrt(std::max(0.0, h_m)); }
// The same from antenna_height_root of each height (computed once per station).
inline double radio_horizon_from_roots_m(double root1, double root2) {
  return 4120.0 * (root1 + root2);
}
inline double radio_horizon_m(double h1_m, double h2_m) {
  return radio_horizon_from_roots_m(antenna_height_root(h1_m), antenna_height_root(h2_m));
}

// Slots a message occupies: 256 bits per slot, of which 168 carry payload (the rest: ramp,
// training, flags, CRC, stuffing reserve). Types 5, 19, 21 take two slots.
inline int slots_for_payload_bits(std::size_t bits) {
  return bits <= 168 ? 1 : (bits <= 424 ? 2 : 3);
}

// Reservations of future slots, a ring over 12 frames (longer than the 8 frames fixed stations
// reserve ahead plus the longest reporting interval of 3 frames). Each entry holds the indices of
// the stations that reserved it.
class ReservationTable {
 public:
  static constexpr std::int64_t kHorizonSlots = 12 * kSlotsPerFrame;
  ReservationTable();
  void reserve(std::int64_t slot, int channel, int station);
  const std::vector<int>& at(std::int64_t slot, int channel) const;
  // Forgets the slots before `slot` (call as time advances).
  void advance_to(std::int64_t slot);

 private:
  std::vector<std::vector<int>>& ring(int channel) { return channel == 0 ? a_ : b_; }
  std::vector<std::vector<int>> a_, b_;
  std::vector<std::int64_t> owner_slot_a_, owner_slot_b_;  // which absolute slot an entry holds
  std::int64_t cleared_to_ = -1;
};

// One burst on the air.
struct AirTransmission {
  std::int64_t slot = 0;
  int length_slots = 1;
  int channel = 0;
  int station = 0;  // index of the transmitting station
  std::uint32_t mmsi = 0;
  int message_type = 0;
  double x_m = 0.0, y_m = 0.0, antenna_height_m = 0.0;
  double power_dbm = 41.0;  // 12.5 W (class A, base station, AtoN); class B CS 2 W = 33 dBm
  std::vector<std::uint8_t> bits;
  double fix_utc_s = 0.0;  // the UTC of the data (the report's time stamp)
};

struct ReceiverSite {
  double x_m = 0.0, y_m = 0.0, antenna_height_m = 0.0;
  double max_range_m = 0.0;
  int own_station = -1;  // a ship's receiver does not receive its own transmitter
};

struct ReceptionCounters {
  std::uint64_t received = 0;
  std::uint64_t lost_collision = 0;  // in range, destroyed by an overlapping transmission
  std::uint64_t captured = 0;        // received although overlapped (capture effect)
  std::uint64_t out_of_range = 0;    // beyond the radio horizon or the maximum range
};

// Range between a transmitter and a receiver: the radio horizon, capped by the receiver's max.
double reception_range_m(double tx_height_m, const ReceiverSite& rx);

// The transmissions of `burst` (all that overlap one another in time must be in it) that
// `rx` decodes, as indices into `burst`, in the order of `burst`. Only the transmissions with
// index in [first, last) are judged; the others only interfere.
std::vector<std::size_t> receive(const std::vector<AirTransmission>& burst, std::size_t first,
                                 std::size_t last, const ReceiverSite& rx,
                                 std::optional<double> capture_ratio_db,
                                 ReceptionCounters& counters);

}  // namespace vw::ais

#include "protocols/asterix_cat010.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vw::protocols::cat010 {

namespace {

constexpr double kMetresPerNauticalMile = 1852.0;

class Fields {
 public:
  explicit Fields(int* clamped) : clamped_(clamped) {}
  // Rounded to the LSB and clamped to [lo, hi].
  long long scaled(double value, double lsb, long long lo, long long hi) {
    const double q = std::round(value / lsb);
    if (!(q >= static_cast<double>(lo) && q <= static_cast<double>(hi))) {
      if (clamped_) ++*clamped_;
      if (!(q >= static_cast<double>(lo))) return lo;  // NaN too
      return hi;
    }
    return static_cast<long long>(q);
  }
  // An angle in units of 360°/2^bits, wrapped.
  static std::uint32_t angle(double deg, int bits) {
    const double turns = deg / 360.0 - std::floor(deg / 360.0);
    const auto full = static_cast<long long>(1) << bits;
    return static_cast<std::uint32_t>(std::llround(turns * static_cast<double>(full)) % full);
  }

 private:
  int* clamped_;
};

void put(std::vector<std::uint8_t>& o, std::uint64_t v, int octets) {
  for (int k = octets - 1; k >= 0; --k) o.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

}  // namespace

std::vector<std::uint8_t> encode_record(const TargetReport& r, int* clamped) {
  Fields f(clamped);
  bool present[28] = {};  // by FRN − 1
  std::vector<std::uint8_t> items;
  // FRN 1: I010/010.
  present[0] = true;
  items.push_back(r.source.sac);
  items.push_back(r.source.sic);
  // FRN 2: I010/000.
  present[1] = true;
  items.push_back(static_cast<std::uint8_t>(r.type));
  if (r.type == MessageType::kTargetReport) {
    // FRN 3: I010/020, TYP in bits 8–6; DCR, CHN, GBS, CRT 0; no extension.
    present[2] = true;
    items.push_back(static_cast<std::uint8_t>(static_cast<unsigned>(r.detection) << 5));
  }
  if (r.time_of_day_s) {  // FRN 4: I010/140.
    present[3] = true;
    double tod = std::fmod(*r.time_of_day_s, 86400.0);
    if (tod < 0) tod += 86400.0;
    put(items, static_cast<std::uint64_t>(std::llround(tod * 128.0)) % (86400u * 128u), 3);
  }
  if (r.lat_deg && r.lon_deg) {  // FRN 5: I010/041, two's complement, 180/2^31.
    present[4] = true;
    const double lsb = 180.0 / 2147483648.0;
    put(items, static_cast<std::uint32_t>(f.scaled(*r.lat_deg, lsb, -1073741824, 1073741824)), 4);
    put(items, static_cast<std::uint32_t>(f.scaled(*r.lon_deg, lsb, -2147483648LL, 2147483647)), 4);
  }
  if (r.range_m && r.azimuth_deg) {  // FRN 6: I010/040.
    present[5] = true;
    put(items, static_cast<std::uint64_t>(f.scaled(*r.range_m, 1.0, 0, 65535)), 2);
    put(items, Fields::angle(*r.azimuth_deg, 16), 2);
  }
  if (r.x_m && r.y_m) {  // FRN 7: I010/042.
    present[6] = true;
    put(items, static_cast<std::uint16_t>(f.scaled(*r.x_m, 1.0, -32768, 32767)), 2);
    put(items, static_cast<std::uint16_t>(f.scaled(*r.y_m, 1.0, -32768, 32767)), 2);
  }
  if (r.ground_speed_mps && r.track_angle_deg) {  // FRN 8: I010/200.
    present[7] = true;
    const double nm_per_s = *r.ground_speed_mps / kMetresPerNauticalMile;
    put(items, static_cast<std::uint64_t>(f.scaled(nm_per_s, std::ldexp(1.0, -14), 0, 65535)), 2);
    put(items, Fields::angle(*r.track_angle_deg, 16), 2);
  }
  if (r.vx_mps && r.vy_mps) {  // FRN 9: I010/202.
    present[8] = true;
    put(items, static_cast<std::uint16_t>(f.scaled(*r.vx_mps, 0.0625, -32768, 32767)), 2);
    put(items, static_cast<std::uint16_t>(f.scaled(*r.vy_mps, 0.0625, -32768, 32767)), 2);
  }
  if (r.track_number) {  // FRN 10: I010/161, 4 spare bits + 12 bits.
    present[9] = true;
    put(items, static_cast<std::uint64_t>(f.scaled(*r.track_number, 1.0, 0, 4095)), 2);
  }
  if (r.status) {  // FRN 11: I010/170, first part only.
    present[10] = true;
    const TrackStatus& s = *r.status;
    items.push_back(static_cast<std::uint8_t>(
        (s.confirmed ? 0 : 0x80) | (s.last_report ? 0x40 : 0) |
        (static_cast<unsigned>(s.coasting) << 4) | (s.smoothed ? 0x02 : 0)));
  }
  if (r.size) {  // FRN 19: I010/270, length, orientation, width (each 7 bits + FX).
    present[18] = true;
    items.push_back(static_cast<std::uint8_t>(f.scaled(r.size->length_m, 1.0, 0, 127) << 1 | 1));
    items.push_back(static_cast<std::uint8_t>(Fields::angle(r.size->orientation_deg, 7) << 1 | 1));
    items.push_back(static_cast<std::uint8_t>(f.scaled(r.size->width_m, 1.0, 0, 127) << 1));
  }
  if (r.sigma) {  // FRN 22: I010/500.
    present[21] = true;
    items.push_back(static_cast<std::uint8_t>(f.scaled(r.sigma->x_m, 0.25, 0, 255)));
    items.push_back(static_cast<std::uint8_t>(f.scaled(r.sigma->y_m, 0.25, 0, 255)));
    put(items, static_cast<std::uint16_t>(f.scaled(r.sigma->xy_m2, 0.25, -32768, 32767)), 2);
  }
  if (r.amplitude) {  // FRN 24: I010/131.
    present[23] = true;
    items.push_back(static_cast<std::uint8_t>(f.scaled(*r.amplitude, 1.0, 0, 255)));
  }
  int last = 0;
  for (int k = 0; k < 28; ++k)
    if (present[k]) last = k;
  const int octets = last / 7 + 1;
  std::vector<std::uint8_t> record;
  record.reserve(static_cast<std::size_t>(octets) + items.size());
  for (int o = 0; o < octets; ++o) {
    std::uint8_t b = o + 1 < octets ? 1 : 0;  // FX
    for (int k = 0; k < 7; ++k)
      if (present[o * 7 + k]) b = static_cast<std::uint8_t>(b | (0x80 >> k));
    record.push_back(b);
  }
  record.insert(record.end(), items.begin(), items.end());
  return record;
}

std::vector<std::vector<std::uint8_t>> pack_records(
    const std::vector<std::vector<std::uint8_t>>& records, std::size_t max_datagram_bytes) {
  std::vector<std::vector<std::uint8_t>> blocks;
  std::vector<std::uint8_t> block;
  auto finish = [&]() {
    if (block.empty()) return;
    block[1] = static_cast<std::uint8_t>(block.size() >> 8);
    block[2] = static_cast<std::uint8_t>(block.size());
    blocks.push_back(std::move(block));
    block.clear();
  };
  for (const auto& r : records) {
    if (r.size() + 3 > std::min<std::size_t>(max_datagram_bytes, 65535))
      throw std::invalid_argument("CAT010 record of " + std::to_string(r.size()) +
                                  " octets does not fit a data block");
    if (!block.empty() && block.size() + r.size() > max_datagram_bytes) finish();
    if (block.empty()) block = {kCategory, 0, 0};
    block.insert(block.end(), r.begin(), r.end());
  }
  finish();
  return blocks;
}

}  // namespace vw::protocols::cat010

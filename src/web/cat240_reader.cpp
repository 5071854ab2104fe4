#include "web/cat240_reader.h"

namespace vw::web {
namespace {

std::uint32_t be(const std::uint8_t* p, int octets) {
  std::uint32_t v = 0;
  for (int i = 0; i < octets; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

std::optional<Cat240Message> read_cat240(const std::uint8_t* data, std::size_t size) {
  if (size < 4 || data[0] != 240) return std::nullopt;
  const std::size_t length = be(data + 1, 2);
  if (length > size || length < 4) return std::nullopt;
  std::size_t at = 3;
  // FSPEC: FRN 1–7 in the first octet, 8–14 in the second (FX, the lowest bit, links them).
  std::vector<bool> present(15, false);
  int frn = 1;
  while (true) {
    if (at >= length) return std::nullopt;
    const std::uint8_t octet = data[at++];
    for (int bit = 7; bit >= 1; --bit, ++frn) {
      if (frn < 15) present[static_cast<std::size_t>(frn)] = (octet >> bit) & 1;
    }
    if ((octet & 1) == 0) break;
    if (frn >= 15) return std::nullopt;  // a third FSPEC octet: items CAT240 does not have
  }
  Cat240Message m;
  auto need = [&](std::size_t n) { return at + n <= length; };
  for (int k = 1; k <= 14; ++k) {
    if (!present[static_cast<std::size_t>(k)]) continue;
    switch (k) {
      case 1:  // I240/010 SAC, SIC
        if (!need(2)) return std::nullopt;
        m.sac = data[at], m.sic = data[at + 1];
        at += 2;
        break;
      case 2:  // I240/000 message type
        if (!need(1)) return std::nullopt;
        m.message_type = data[at++];
        break;
      case 3:  // I240/020 sequence
        if (!need(4)) return std::nullopt;
        at += 4;
        break;
      case 4: {  // I240/030 summary text
        if (!need(1)) return std::nullopt;
        const std::size_t n = data[at];
        if (!need(1 + n)) return std::nullopt;
        m.summary_text.assign(reinterpret_cast<const char*>(data + at + 1), n);
        at += 1 + n;
        break;
      }
      case 5:    // I240/040 video header, ns
      case 6: {  // I240/041 video header, fs
        if (!need(12)) return std::nullopt;
        m.start_azimuth = static_cast<std::uint16_t>(be(data + at, 2));
        m.end_azimuth = static_cast<std::uint16_t>(be(data + at + 2, 2));
        m.start_range_cell = be(data + at + 4, 4);
        m.cell_duration_s = be(data + at + 8, 4) * (k == 5 ? 1e-9 : 1e-15);
        at += 12;
        break;
      }
      case 7: {  // I240/048 resolution
        if (!need(2)) return std::nullopt;
        const int res = data[at + 1];
        if (res < 1 || res > 6) return std::nullopt;
        m.bits_per_cell = 1 << (res - 1);
        at += 2;
        break;
      }
      case 8:  // I240/049 octets and cells
        if (!need(5)) return std::nullopt;
        m.cell_count = be(data + at + 2, 3);
        at += 5;
        break;
      case 9:
      case 10:
      case 11: {  // I240/050, 051, 052 video blocks of 4, 64, 256 octets
        if (!need(1)) return std::nullopt;
        const std::size_t block = k == 9 ? 4 : k == 10 ? 64 : 256;
        const std::size_t octets = data[at] * block;
        if (!need(1 + octets)) return std::nullopt;
        m.video = data + at + 1;
        m.video_octets = octets;
        at += 1 + octets;
        break;
      }
      case 12:  // I240/140 time of day
        if (!need(3)) return std::nullopt;
        at += 3;
        break;
      default: {  // RE, SP: explicit length, the length octet included
        if (!need(1) || data[at] == 0 || !need(data[at])) return std::nullopt;
        at += data[at];
        break;
      }
    }
  }
  if (m.message_type != 1 && m.message_type != 2) return std::nullopt;
  if (m.message_type == 2 &&
      static_cast<std::uint64_t>(m.cell_count) * static_cast<std::uint64_t>(m.bits_per_cell) >
          static_cast<std::uint64_t>(m.video_octets) * 8)
    return std::nullopt;
  return m;
}

std::uint8_t cat240_cell(const Cat240Message& message, std::uint32_t k) {
  if (k >= message.cell_count || message.video == nullptr) return 0;
  const int bits = message.bits_per_cell;
  if (bits >= 8)
    return message.video[static_cast<std::size_t>(k) * static_cast<std::size_t>(bits / 8)];
  const std::size_t bit = static_cast<std::size_t>(k) * static_cast<std::size_t>(bits);
  const int shift = 8 - bits - static_cast<int>(bit % 8);
  return static_cast<std::uint8_t>((message.video[bit / 8] >> shift) & ((1 << bits) - 1));
}

}  // namespace vw::web

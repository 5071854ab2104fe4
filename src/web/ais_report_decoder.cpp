#include "web/ais_report_decoder.h"

namespace vw::web {
namespace {

class BitReader {
 public:
  explicit BitReader(const std::vector<std::uint8_t>& bits) : bits_(bits) {}
  bool has(std::size_t from, std::size_t width) const { return from + width <= bits_.size(); }
  std::uint64_t unsigned_at(std::size_t from, std::size_t width) const {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < width; ++i) v = (v << 1) | (bits_[from + i] & 1u);
    return v;
  }
  std::int64_t signed_at(std::size_t from, std::size_t width) const {
    const std::uint64_t v = unsigned_at(from, width);
    const std::uint64_t sign = std::uint64_t{1} << (width - 1);
    return (v & sign) ? static_cast<std::int64_t>(v) - static_cast<std::int64_t>(sign << 1)
                      : static_cast<std::int64_t>(v);
  }
  // 6-bit text: codes 0..31 are '@'..'_', 32..63 are ' '..'?'.
  std::string text_at(std::size_t from, std::size_t chars) const {
    std::string s;
    for (std::size_t i = 0; i < chars; ++i) {
      const auto c = static_cast<unsigned>(unsigned_at(from + 6 * i, 6));
      s.push_back(static_cast<char>(c < 32 ? c + 64 : c));
    }
    while (!s.empty() && (s.back() == '@' || s.back() == ' ')) s.pop_back();
    return s;
  }

 private:
  const std::vector<std::uint8_t>& bits_;
};

// 1/10000 minute; 181° and 91° mean "not available".
void read_position(const BitReader& r, std::size_t lon_at, AisReport& out) {
  const double lon = static_cast<double>(r.signed_at(lon_at, 28)) / 600000.0;
  const double lat = static_cast<double>(r.signed_at(lon_at + 28, 27)) / 600000.0;
  if (lon >= -180.0 && lon <= 180.0 && lat >= -90.0 && lat <= 90.0) {
    out.lon_deg = lon;
    out.lat_deg = lat;
  }
}

void read_motion(const BitReader& r, std::size_t sog_at, std::size_t cog_at, std::size_t heading_at,
                 AisReport& out) {
  if (const auto sog = r.unsigned_at(sog_at, 10); sog != 1023)
    out.sog_kn = static_cast<double>(sog) / 10.0;
  if (const auto cog = r.unsigned_at(cog_at, 12); cog < 3600)
    out.cog_deg = static_cast<double>(cog) / 10.0;
  if (const auto hdg = r.unsigned_at(heading_at, 9); hdg < 360)
    out.heading_deg = static_cast<double>(hdg);
}

}  // namespace

std::optional<AisReport> decode_ais_report(const std::vector<std::uint8_t>& bits) {
  const BitReader r(bits);
  if (!r.has(0, 38)) return std::nullopt;
  AisReport out;
  out.message_type = static_cast<int>(r.unsigned_at(0, 6));
  out.mmsi = static_cast<std::uint32_t>(r.unsigned_at(8, 30));
  switch (out.message_type) {
    case 1:
    case 2:
    case 3:
      if (!r.has(0, 168)) return std::nullopt;
      out.nav_status = static_cast<int>(r.unsigned_at(38, 4));
      read_position(r, 61, out);
      read_motion(r, 50, 116, 128, out);
      return out;
    case 4:
      if (!r.has(0, 168)) return std::nullopt;
      read_position(r, 79, out);
      return out;
    case 21: {
      if (!r.has(0, 272)) return std::nullopt;
      out.aid_type = static_cast<int>(r.unsigned_at(38, 5));
      std::string name = r.text_at(43, 20);
      // The name extension: whole characters after bit 272 (the rest is padding).
      const std::size_t extension_chars = (bits.size() - 272) / 6;
      if (extension_chars > 0 && name.size() == 20) name += r.text_at(272, extension_chars);
      out.name = name;
      read_position(r, 164, out);
      out.virtual_aid = r.unsigned_at(269, 1) != 0;
      return out;
    }
    case 5:
      if (!r.has(0, 424)) return std::nullopt;
      out.name = r.text_at(112, 20);
      return out;
    case 18:
    case 19:
      if (!r.has(0, out.message_type == 18 ? 168 : 312)) return std::nullopt;
      out.transponder_class = 'B';
      read_position(r, 57, out);
      read_motion(r, 46, 112, 124, out);
      if (out.message_type == 19) out.name = r.text_at(143, 20);
      return out;
    case 24:
      if (!r.has(0, 160)) return std::nullopt;
      out.transponder_class = 'B';
      if (r.unsigned_at(38, 2) != 0) return std::nullopt;  // part B: no name
      out.name = r.text_at(40, 20);
      return out;
    default:
      return std::nullopt;
  }
}

}  // namespace vw::web

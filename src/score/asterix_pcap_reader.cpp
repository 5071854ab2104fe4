// ASTERIX CAT010 and CAT062 track reports from a pcap (docs/score.md): classic pcap (µs or ns,
// either byte order) with Ethernet, Linux cooked (v1, v2), raw IPv4 or BSD loopback framing;
// IPv4 UDP datagrams on any port, each a run of ASTERIX data blocks. Records of other
// categories are skipped. A file cut short is read up to the last whole packet.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "score/local_plane.h"
#include "score/track_file_reader.h"

namespace vw::score {
namespace {

constexpr double kNauticalMileM = 1852.0;

struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
};

std::uint32_t u16(const std::uint8_t* p) { return static_cast<std::uint32_t>(p[0] << 8 | p[1]); }
std::uint32_t u24(const std::uint8_t* p) { return u16(p) << 8 | p[2]; }
std::uint32_t u32(const std::uint8_t* p) { return u24(p) << 8 | p[3]; }
std::int32_t s16(const std::uint8_t* p) { return static_cast<std::int16_t>(u16(p)); }
std::int32_t s24(const std::uint8_t* p) {
  const std::uint32_t v = u24(p);
  return static_cast<std::int32_t>(v & 0x800000 ? v | 0xff000000u : v);
}
std::int32_t s32(const std::uint8_t* p) { return static_cast<std::int32_t>(u32(p)); }

// How one data item is laid out, for skipping the ones we do not read.
enum class Layout { kFixed, kExtended, kRepetitive, kExplicit, kCompound, kUnsupported, kSpare };
struct Item {
  int id;  // e.g. 161; 0 for spare/SP/RE
  Layout layout;
  int size;  // fixed: bytes; extended: bytes per part; repetitive: bytes per repetition
  std::vector<int> subfields = {};  // compound: size of each subfield in order
};

const std::vector<Item>& cat010_uap() {
  static const std::vector<Item> uap = {
      {10, Layout::kFixed, 2},     {0, Layout::kFixed, 1},        {20, Layout::kExtended, 1},
      {140, Layout::kFixed, 3},    {41, Layout::kFixed, 8},       {40, Layout::kFixed, 4},
      {42, Layout::kFixed, 4},     {200, Layout::kFixed, 4},      {202, Layout::kFixed, 4},
      {161, Layout::kFixed, 2},    {170, Layout::kExtended, 1},   {60, Layout::kFixed, 2},
      {220, Layout::kFixed, 3},    {245, Layout::kFixed, 7},      {250, Layout::kRepetitive, 8},
      {300, Layout::kFixed, 1},    {90, Layout::kFixed, 2},       {91, Layout::kFixed, 2},
      {270, Layout::kExtended, 1}, {550, Layout::kFixed, 1},      {310, Layout::kFixed, 1},
      {500, Layout::kFixed, 4},    {280, Layout::kRepetitive, 2}, {131, Layout::kFixed, 1},
      {210, Layout::kFixed, 2},    {0, Layout::kSpare, 0},        {-1, Layout::kExplicit, 0},
      {-2, Layout::kExplicit, 0}};
  return uap;
}

const std::vector<Item>& cat062_uap() {
  static const std::vector<Item> uap = {{10, Layout::kFixed, 2},
                                        {0, Layout::kSpare, 0},
                                        {15, Layout::kFixed, 1},
                                        {70, Layout::kFixed, 3},
                                        {105, Layout::kFixed, 8},
                                        {100, Layout::kFixed, 6},
                                        {185, Layout::kFixed, 4},
                                        {210, Layout::kFixed, 2},
                                        {60, Layout::kFixed, 2},
                                        {245, Layout::kFixed, 7},
                                        {380, Layout::kUnsupported, 0},
                                        {40, Layout::kFixed, 2},
                                        {80, Layout::kExtended, 1},
                                        {290, Layout::kCompound, 0, {1, 1, 1, 1, 2, 1, 1, 1, 1, 1}},
                                        {200, Layout::kFixed, 1},
                                        {295, Layout::kCompound, 0, std::vector<int>(31, 1)},
                                        {136, Layout::kFixed, 2},
                                        {130, Layout::kFixed, 2},
                                        {135, Layout::kFixed, 2},
                                        {220, Layout::kFixed, 2},
                                        {390, Layout::kUnsupported, 0},
                                        {270, Layout::kExtended, 1},
                                        {300, Layout::kFixed, 1},
                                        {110, Layout::kUnsupported, 0},
                                        {120, Layout::kFixed, 2},
                                        {510, Layout::kExtended, 3},
                                        {500, Layout::kCompound, 0, {4, 2, 4, 1, 1, 2, 2, 1}},
                                        {340, Layout::kCompound, 0, {2, 4, 2, 2, 2, 1}},
                                        {0, Layout::kSpare, 0},
                                        {0, Layout::kSpare, 0},
                                        {0, Layout::kSpare, 0},
                                        {0, Layout::kSpare, 0},
                                        {0, Layout::kSpare, 0},
                                        {-2, Layout::kExplicit, 0},
                                        {-1, Layout::kExplicit, 0}};
  return uap;
}

// Bytes taken by an item at p (at most `left`), or 0 when it does not fit or is unsupported.
std::size_t item_size(const Item& item, const std::uint8_t* p, std::size_t left) {
  switch (item.layout) {
    case Layout::kFixed:
      return static_cast<std::size_t>(item.size) <= left ? static_cast<std::size_t>(item.size) : 0;
    case Layout::kExtended: {
      std::size_t n = 0;
      do {
        n += static_cast<std::size_t>(item.size);
        if (n > left) return 0;
      } while (p[n - 1] & 1);
      return n;
    }
    case Layout::kRepetitive: {
      if (left < 1) return 0;
      const std::size_t n =
          1 + static_cast<std::size_t>(p[0]) * static_cast<std::size_t>(item.size);
      return n <= left ? n : 0;
    }
    case Layout::kExplicit:
      return left >= 1 && p[0] >= 1 && p[0] <= left ? p[0] : 0;
    case Layout::kCompound: {
      std::size_t head = 0;
      std::vector<int> present;
      int bit = 0;
      do {
        if (head >= left) return 0;
        for (int b = 7; b >= 1; --b, ++bit) {
          if (p[head] >> b & 1) present.push_back(bit);
        }
        ++head;
      } while (p[head - 1] & 1);
      std::size_t n = head;
      for (int k : present) {
        if (k >= static_cast<int>(item.subfields.size())) return 0;
        n += static_cast<std::size_t>(item.subfields[static_cast<std::size_t>(k)]);
      }
      return n <= left ? n : 0;
    }
    case Layout::kUnsupported:
    case Layout::kSpare:
      return 0;
  }
  return 0;
}

struct RecordFields {
  int sac = -1, sic = -1;
  int message_type = 1;
  std::optional<double> tod_s;
  std::optional<int> track;
  std::optional<core::GeoPoint> wgs84;
  std::optional<std::array<double, 2>> polar;      // rho m, theta deg
  std::optional<std::array<double, 2>> cartesian;  // x, y m
  std::optional<std::array<double, 2>> velocity;   // vx, vy m/s (east, north)
};

void read_item(int category, int id, const std::uint8_t* p, RecordFields& r) {
  if (id == 10) r.sac = p[0], r.sic = p[1];
  if (category == 10) {
    if (id == 0) r.message_type = p[0];
    if (id == 140) r.tod_s = u24(p) / 128.0;
    if (id == 41)
      r.wgs84 = core::GeoPoint{s32(p) * 180.0 / 2147483648.0, s32(p + 4) * 180.0 / 2147483648.0};
    if (id == 40)
      r.polar = std::array<double, 2>{static_cast<double>(u16(p)), u16(p + 2) * 360.0 / 65536.0};
    if (id == 42)
      r.cartesian =
          std::array<double, 2>{static_cast<double>(s16(p)), static_cast<double>(s16(p + 2))};
    if (id == 200) {
      const double speed = u16(p) / 16384.0 * kNauticalMileM, course = u16(p + 2) * 360.0 / 65536.0;
      if (!r.velocity)
        r.velocity = std::array<double, 2>{speed * std::sin(course * std::numbers::pi / 180.0),
                                           speed * std::cos(course * std::numbers::pi / 180.0)};
    }
    if (id == 202) r.velocity = std::array<double, 2>{s16(p) / 16.0, s16(p + 2) / 16.0};
    if (id == 161) r.track = static_cast<int>(u16(p) & 0x0fff);
  } else {
    if (id == 70) r.tod_s = u24(p) / 128.0;
    if (id == 105)
      r.wgs84 = core::GeoPoint{s32(p) * 180.0 / 33554432.0, s32(p + 4) * 180.0 / 33554432.0};
    if (id == 100) r.cartesian = std::array<double, 2>{s24(p) / 2.0, s24(p + 3) / 2.0};
    if (id == 185) r.velocity = std::array<double, 2>{s16(p) / 4.0, s16(p + 2) / 4.0};
    if (id == 40) r.track = static_cast<int>(u16(p));
  }
}

class PcapTracks {
 public:
  PcapTracks(const std::string& path, const TrackReadContext& context, TrackFile& out)
      : path_(path), context_(context), out_(out) {}

  // One UDP payload; packet_utc_s: the pcap time stamp.
  void datagram(Bytes d, double packet_utc_s, long packet) {
    std::size_t at = 0;
    while (at + 3 <= d.n) {
      const int category = d.p[at];
      const std::size_t len = u16(d.p + at + 1);
      if (len < 3 || at + len > d.n) {
        ++malformed_;
        return;
      }
      if (category == 10 || category == 62)
        block(category, {d.p + at + 3, len - 3}, packet_utc_s, packet);
      else
        ++other_categories_;
      at += len;
    }
  }

  void finish() {
    auto warn = [&](long n, const std::string& what) {
      if (n) out_.warnings.push_back(path_ + ": " + std::to_string(n) + " " + what);
    };
    warn(malformed_, "ASTERIX blocks or records malformed (rest of the block skipped)");
    warn(unsupported_,
         "CAT062 records with I062/380, 390 or 110 (not decoded; rest of the block skipped)");
    warn(no_position_,
         "track reports without a usable position (CAT010 040/042 need the radar's SAC/SIC in the "
         "scenario)");
    warn(other_categories_, "ASTERIX blocks of other categories skipped");
    warn(non_udp_, "packets other than IPv4 UDP skipped");
  }

  void count_non_udp() { ++non_udp_; }

 private:
  void block(int category, Bytes b, double packet_utc_s, long packet) {
    const std::vector<Item>& uap = category == 10 ? cat010_uap() : cat062_uap();
    std::size_t at = 0;
    while (at < b.n) {
      // FSPEC
      std::vector<int> frns;
      int frn = 0;
      std::size_t fspec = 0;
      do {
        if (at + fspec >= b.n) {
          ++malformed_;
          return;
        }
        for (int bit = 7; bit >= 1; --bit, ++frn) {
          if (b.p[at + fspec] >> bit & 1) frns.push_back(frn);
        }
        ++fspec;
      } while (b.p[at + fspec - 1] & 1);
      at += fspec;
      RecordFields r;
      for (int k : frns) {
        if (k >= static_cast<int>(uap.size())) {
          ++malformed_;
          return;
        }
        const Item& item = uap[static_cast<std::size_t>(k)];
        if (item.layout == Layout::kUnsupported) {
          ++unsupported_;
          return;
        }
        const std::size_t size = item_size(item, b.p + at, b.n - at);
        if (size == 0) {
          ++malformed_;
          return;
        }
        read_item(category, item.id, b.p + at, r);
        at += size;
      }
      record(category, r, packet_utc_s, packet);
    }
  }

  void record(int category, const RecordFields& r, double packet_utc_s, long /*packet*/) {
    if (category == 10 && r.message_type != 1) return;  // status messages
    if (!r.track) return;                               // plots: not tracks
    TrackSample s;
    // Time of day on the packet's day, or the day before / after when near midnight.
    double utc = packet_utc_s;
    if (r.tod_s) {
      const double day = std::floor(packet_utc_s / 86400.0) * 86400.0;
      utc = day + *r.tod_s;
      if (utc - packet_utc_s > 43200.0) utc -= 86400.0;
      if (packet_utc_s - utc > 43200.0) utc += 86400.0;
    }
    s.t_s = utc - context_.start_utc_s;
    if (category == 10) out_.cat010_sources.insert({r.sac, r.sic});
    s.track_id = "cat" + std::to_string(category) + ":" + std::to_string(r.sac) + "/" +
                 std::to_string(r.sic) + ":" + std::to_string(*r.track);
    if (r.wgs84) {
      s.lat_deg = r.wgs84->lat_deg, s.lon_deg = r.wgs84->lon_deg;
    } else if (category == 10 && (r.cartesian || r.polar)) {
      const auto site = context_.radar_sites.find({r.sac, r.sic});
      if (site == context_.radar_sites.end()) {
        ++no_position_;
        return;
      }
      double x = 0, y = 0;
      if (r.cartesian) {
        x = (*r.cartesian)[0], y = (*r.cartesian)[1];
      } else {
        x = (*r.polar)[0] * std::sin((*r.polar)[1] * std::numbers::pi / 180.0);
        y = (*r.polar)[0] * std::cos((*r.polar)[1] * std::numbers::pi / 180.0);
      }
      // East/north of the radar (the local plane at the site; the midpoint latitude's scale).
      const LocalPlane at_site(site->second);
      const core::GeoPoint first = at_site.to_geo(x, y);
      const LocalPlane at_mid({(site->second.lat_deg + first.lat_deg) / 2, site->second.lon_deg});
      const core::GeoPoint g = at_mid.to_geo(x, y);
      s.lat_deg = first.lat_deg;
      s.lon_deg = g.lon_deg;
    } else {
      ++no_position_;
      return;
    }
    if (r.velocity) {
      s.has_velocity = true;
      s.sog_mps = std::hypot((*r.velocity)[0], (*r.velocity)[1]);
      s.cog_deg = std::fmod(
          std::atan2((*r.velocity)[0], (*r.velocity)[1]) * 180.0 / std::numbers::pi + 360.0, 360.0);
    }
    out_.samples.push_back(std::move(s));
  }

  std::string path_;
  const TrackReadContext& context_;
  TrackFile& out_;
  long malformed_ = 0, unsupported_ = 0, no_position_ = 0, other_categories_ = 0, non_udp_ = 0;
};

}  // namespace

TrackFile read_asterix_pcap(const std::string& path, const TrackReadContext& context) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the tracks file");
  const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  TrackFile out;
  out.file = path;
  out.format = "pcap";
  if (data.size() < 24) throw std::runtime_error(path + ": byte 0: shorter than a pcap header");
  const std::uint32_t magic_be = u32(data.data());
  bool swapped = false, nanoseconds = false;
  if (magic_be == 0xa1b2c3d4)
    swapped = false;
  else if (magic_be == 0xd4c3b2a1)
    swapped = true;
  else if (magic_be == 0xa1b23c4d)
    nanoseconds = true;
  else if (magic_be == 0x4d3cb2a1)
    swapped = true, nanoseconds = true;
  else
    throw std::runtime_error(path +
                             ": byte 0: not a classic pcap (pcapng? convert with "
                             "`editcap -F pcap IN OUT`)");
  // swapped: the file is little-endian (u32 reads big-endian).
  auto word = [&](std::size_t at) {
    const std::uint8_t* p = data.data() + at;
    return swapped ? static_cast<std::uint32_t>(p[0] | p[1] << 8 | p[2] << 16) |
                         static_cast<std::uint32_t>(p[3]) << 24
                   : u32(p);
  };
  const std::uint32_t link = word(20) & 0x0fffffff;
  PcapTracks tracks(path, context, out);
  std::size_t at = 24;
  long packet = 0;
  while (at < data.size()) {
    if (at + 16 > data.size()) {
      out.partial = PartialRead{path, "byte " + std::to_string(at) + " (packet " +
                                          std::to_string(packet + 1) + ": header cut short)"};
      break;
    }
    const double ts = word(at) + word(at + 4) * (nanoseconds ? 1e-9 : 1e-6);
    const std::size_t caplen = word(at + 8);
    if (at + 16 + caplen > data.size()) {
      out.partial = PartialRead{path, "byte " + std::to_string(at) + " (packet " +
                                          std::to_string(packet + 1) + ": data cut short)"};
      break;
    }
    ++packet;
    const std::uint8_t* p = data.data() + at + 16;
    std::size_t n = caplen;
    std::size_t ip = 0;
    bool ipv4 = false;
    if (link == 1 && n >= 14) {  // Ethernet, maybe one VLAN tag
      std::uint32_t type = u16(p + 12);
      ip = 14;
      if (type == 0x8100 && n >= 18) type = u16(p + 16), ip = 18;
      ipv4 = type == 0x0800;
    } else if (link == 113 && n >= 16) {  // Linux cooked v1
      ipv4 = u16(p + 14) == 0x0800, ip = 16;
    } else if (link == 276 && n >= 20) {  // Linux cooked v2
      ipv4 = u16(p) == 0x0800, ip = 20;
    } else if (link == 101 || link == 228) {  // raw IPv4
      ipv4 = n > 0 && (p[0] >> 4) == 4;
    } else if (link == 0 && n >= 4) {  // BSD loopback: AF_INET = 2 in host order
      ipv4 = p[0] == 2 || p[3] == 2, ip = 4;
    }
    at += 16 + caplen;
    if (!ipv4 || n < ip + 20) {
      tracks.count_non_udp();
      continue;
    }
    const std::uint8_t* h = p + ip;
    const std::size_t ihl = static_cast<std::size_t>(h[0] & 0x0f) * 4;
    const std::size_t total = u16(h + 2);
    const bool fragment = (u16(h + 6) & 0x3fff) != 0;
    if (h[9] != 17 || fragment || ihl < 20 || n < ip + ihl + 8) {
      tracks.count_non_udp();
      continue;
    }
    const std::size_t udp_len = u16(h + ihl + 4);
    n = std::min({n - ip - ihl, total >= ihl ? total - ihl : 0, udp_len});
    if (n < 8) {
      tracks.count_non_udp();
      continue;
    }
    tracks.datagram({h + ihl + 8, n - 8}, ts, packet);
  }
  tracks.finish();
  return out;
}

}  // namespace vw::score

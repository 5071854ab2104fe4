#include "web/cat240_pcap_index.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>

#include "web/cat240_reader.h"

namespace vw::web {
namespace {

constexpr double kSpeedOfLightMps = 299792458.0;
constexpr std::size_t kGlobalHeaderBytes = 24;
constexpr std::size_t kRecordHeaderBytes = 16;

std::uint32_t big_endian(const std::uint8_t* p, int octets) {
  std::uint32_t v = 0;
  for (int i = 0; i < octets; ++i) v = (v << 8) | p[i];
  return v;
}

// The UDP payload of one captured IPv4 frame (Ethernet with an optional VLAN tag, Linux cooked
// v1/v2, raw IPv4, BSD loopback); size 0 for anything else.
std::pair<const std::uint8_t*, std::size_t> udp_payload(const std::uint8_t* p, std::size_t n,
                                                        std::uint32_t link) {
  std::size_t ip = 0;
  bool ipv4 = false;
  if (link == 1 && n >= 14) {
    std::uint32_t type = big_endian(p + 12, 2);
    ip = 14;
    if (type == 0x8100 && n >= 18) type = big_endian(p + 16, 2), ip = 18;
    ipv4 = type == 0x0800;
  } else if (link == 113 && n >= 16) {
    ipv4 = big_endian(p + 14, 2) == 0x0800, ip = 16;
  } else if (link == 276 && n >= 20) {
    ipv4 = big_endian(p, 2) == 0x0800, ip = 20;
  } else if (link == 101 || link == 228) {
    ipv4 = n > 0 && (p[0] >> 4) == 4;
  } else if (link == 0 && n >= 4) {
    ipv4 = p[0] == 2 || p[3] == 2, ip = 4;
  }
  if (!ipv4 || n < ip + 20) return {nullptr, 0};
  const std::uint8_t* h = p + ip;
  const std::size_t ihl = static_cast<std::size_t>(h[0] & 0x0f) * 4;
  const bool fragment = (big_endian(h + 6, 2) & 0x3fff) != 0;
  if (h[9] != 17 || fragment || ihl < 20 || n < ip + ihl + 8) return {nullptr, 0};
  const std::size_t udp_length = big_endian(h + ihl + 4, 2);
  const std::size_t payload = std::min(n - ip - ihl, udp_length);
  if (payload < 8) return {nullptr, 0};
  return {h + ihl + 8, payload - 8};
}

// The packets of a classic pcap from a byte offset on, read in order.
class PcapReader {
 public:
  PcapReader(const std::string& path, bool swapped, bool nanoseconds)
      : swapped_(swapped), nanoseconds_(nanoseconds) {
    // A large buffer, set before the file is opened: the index reads every packet once.
    in_.rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    in_.open(path, std::ios::binary);
    if (!in_) throw std::runtime_error(path + ": cannot be read");
  }
  void seek(std::uint64_t at) {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
  }
  // One record's header; false at the end of the file or when it is cut short.
  bool header(double& utc_s, std::size_t& captured) {
    std::uint8_t h[kRecordHeaderBytes];
    if (!in_.read(reinterpret_cast<char*>(h), sizeof h)) return false;
    utc_s = word(h) + word(h + 4) * (nanoseconds_ ? 1e-9 : 1e-6);
    captured = word(h + 8);
    return true;
  }
  bool data(std::size_t captured, std::vector<std::uint8_t>& out) {
    out.resize(captured);
    return static_cast<bool>(
        in_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(captured)));
  }
  std::uint32_t word(const std::uint8_t* p) const { return file_word(p, swapped_); }
  static std::uint32_t file_word(const std::uint8_t* p, bool swapped) {
    return swapped ? big_endian(p, 4)
                   : static_cast<std::uint32_t>(p[0] | p[1] << 8 | p[2] << 16) |
                         static_cast<std::uint32_t>(p[3]) << 24;
  }

 private:
  std::vector<char> buffer_ = std::vector<char>(1 << 20);
  std::ifstream in_;
  bool swapped_, nanoseconds_;
};

int spoke_of(std::uint16_t azimuth, int azimuths) {
  return static_cast<int>(std::lround(azimuth * static_cast<double>(azimuths) / 65536.0)) %
         azimuths;
}

}  // namespace

Cat240PcapIndex::Cat240PcapIndex(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const std::uint64_t file_bytes = std::filesystem::file_size(path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot be read (" + ec.message() + ")");
  if (file_bytes < kGlobalHeaderBytes)
    throw std::runtime_error(path_ + ": byte 0: shorter than a pcap header (24 bytes)");
  {
    std::ifstream in(path_, std::ios::binary);
    std::uint8_t h[kGlobalHeaderBytes];
    if (!in.read(reinterpret_cast<char*>(h), sizeof h))
      throw std::runtime_error(path_ + ": cannot be read");
    const std::uint32_t magic = big_endian(h, 4);
    if (magic == 0xd4c3b2a1 || magic == 0x4d3cb2a1) {
      swapped_ = false;  // little-endian, as vwsim writes it
    } else if (magic == 0xa1b2c3d4 || magic == 0xa1b23c4d) {
      swapped_ = true;
    } else {
      throw std::runtime_error(path_ +
                               ": byte 0: not a classic pcap (pcapng? convert with `editcap -F "
                               "pcap IN OUT`)");
    }
    nanoseconds_ = magic == 0x4d3cb2a1 || magic == 0xa1b23c4d;
    link_type_ = PcapReader::file_word(h + 20, swapped_) & 0x0fffffff;
  }

  PcapReader reader(path_, swapped_, nanoseconds_);
  reader.seek(kGlobalHeaderBytes);
  std::uint64_t at = kGlobalHeaderBytes;
  long packet = 0;
  std::vector<std::uint8_t> frame;
  std::optional<Cat240Revolution> open;
  bool open_broken = false;  // the radar stopped within it (a failure): it is not complete
  int last_spoke = -1;
  double last_video_utc_s = -1.0, spoke_interval_s = 0.0;
  bool video_seen = false;
  std::uint32_t cells_seen = 0;
  auto close_open = [&] {
    if (open && open->spokes > 0 && !open_broken) revolutions_.push_back(*open);
    open.reset();
    open_broken = false;
  };
  while (at < file_bytes) {
    double utc_s = 0.0;
    std::size_t captured = 0;
    if (at + kRecordHeaderBytes > file_bytes || !reader.header(utc_s, captured)) {
      warning_ = path_ + ": cut short at byte " + std::to_string(at) + " (packet " +
                 std::to_string(packet + 1) + ": its header)";
      break;
    }
    if (at + kRecordHeaderBytes + captured > file_bytes || !reader.data(captured, frame)) {
      warning_ = path_ + ": cut short at byte " + std::to_string(at) + " (packet " +
                 std::to_string(packet + 1) + ": its data)";
      break;
    }
    ++packet;
    const std::uint64_t record = at;
    at += kRecordHeaderBytes + captured;
    const auto [payload, payload_bytes] = udp_payload(frame.data(), frame.size(), link_type_);
    const auto m = payload ? read_cat240(payload, payload_bytes) : std::nullopt;
    if (!m) continue;
    // A pause of many spoke intervals: the radar failed and sent nothing (docs/radar.md); the
    // revolution it began in is not whole.
    if ((m->message_type == 1 || m->start_range_cell == 0) && last_video_utc_s >= 0.0) {
      const double gap_s = utc_s - last_video_utc_s;
      if (spoke_interval_s > 0.0 && gap_s > 8.0 * spoke_interval_s) {
        open_broken = true;
        last_video_utc_s = -1.0;  // the gap counted once: not again for the spoke after a summary
      } else if (m->message_type == 2 && gap_s > 0.0 &&
                 (spoke_interval_s == 0.0 || gap_s < spoke_interval_s)) {
        spoke_interval_s = gap_s;
      }
    }
    if (m->message_type == 1) {
      close_open();
      if (geometry_.radar_id.empty()) {
        static const std::regex summary(
            R"(Virtual Waterway radar (.+); [A-Z]+ band; ([0-9]+) ACP; ([0-9]+) cells)");
        std::smatch match;
        if (std::regex_match(m->summary_text, match, summary)) {
          geometry_.radar_id = match[1];
          geometry_.azimuths = std::stoi(match[2]);
          geometry_.range_cells = std::stoi(match[3]);
        }
      }
      open = Cat240Revolution{record, at, utc_s, utc_s, 0};
      last_spoke = -1;
      continue;
    }
    if (!video_seen) {
      video_seen = true;
      geometry_.cell_size_m = m->cell_duration_s * kSpeedOfLightMps / 2.0;
      geometry_.video_bits = std::min(8, m->bits_per_cell);
      if (geometry_.azimuths <= 0) {
        const int width = (m->end_azimuth - m->start_azimuth + 65536) % 65536;
        geometry_.azimuths = width > 0 ? static_cast<int>(std::lround(65536.0 / width)) : 4096;
      }
    }
    cells_seen = std::max(cells_seen, m->start_range_cell + m->cell_count);
    const int spoke = spoke_of(m->start_azimuth, geometry_.azimuths);
    if (m->start_range_cell == 0) last_video_utc_s = utc_s;
    // A revolution without its summary (the radar failed over spoke 0) ends where the azimuth
    // turns back.
    if (!open || (m->start_range_cell == 0 && spoke < last_spoke)) {
      const bool starts_within = spoke != 0;  // no summary, and not from its first spoke
      close_open();
      open = Cat240Revolution{record, at, utc_s, utc_s, 0};
      open_broken = starts_within;
    }
    if (m->start_range_cell == 0) ++open->spokes;
    last_spoke = spoke;
    open->end_byte = at;
    open->last_utc_s = utc_s;
  }
  // The last revolution counts when its last spoke came (the run may end within one).
  if (!warning_ && open && last_spoke == geometry_.azimuths - 1) close_open();
  if (!video_seen) {
    throw std::runtime_error(path_ + ": no CAT240 video message in " + std::to_string(packet) +
                             " packets (not a radar video pcap)");
  }
  if (geometry_.radar_id.empty()) geometry_.radar_id = std::filesystem::path(path_).stem().string();
  if (geometry_.range_cells <= 0) geometry_.range_cells = static_cast<int>(cells_seen);
  geometry_.max_range_m = geometry_.range_cells * geometry_.cell_size_m;
  if (revolutions_.size() >= 2) {
    geometry_.rotation_period_s =
        (revolutions_.back().first_utc_s - revolutions_.front().first_utc_s) /
        static_cast<double>(revolutions_.size() - 1);
  } else if (revolutions_.size() == 1 && geometry_.azimuths > 1) {
    const Cat240Revolution& r = revolutions_.front();
    geometry_.rotation_period_s =
        (r.last_utc_s - r.first_utc_s) * geometry_.azimuths / (geometry_.azimuths - 1);
  }
  if (warning_) {
    *warning_ +=
        ": " + std::to_string(revolutions_.size()) + " complete revolutions before it are replayed";
  }
}

std::optional<std::size_t> Cat240PcapIndex::complete_at(double utc_s) const {
  const auto it =
      std::upper_bound(revolutions_.begin(), revolutions_.end(), utc_s + 1e-6,
                       [](double t, const Cat240Revolution& r) { return t < r.last_utc_s; });
  if (it == revolutions_.begin()) return std::nullopt;
  return static_cast<std::size_t>(it - revolutions_.begin()) - 1;
}

std::vector<std::uint8_t> Cat240PcapIndex::cells_of(std::size_t k) const {
  const Cat240Revolution& r = revolutions_.at(k);
  const auto azimuths = static_cast<std::size_t>(geometry_.azimuths);
  const auto range_cells = static_cast<std::size_t>(geometry_.range_cells);
  std::vector<std::uint8_t> cells(azimuths * range_cells, 0);
  PcapReader reader(path_, swapped_, nanoseconds_);
  reader.seek(r.first_byte);
  std::uint64_t at = r.first_byte;
  std::vector<std::uint8_t> frame;
  while (at < r.end_byte) {
    double utc_s = 0.0;
    std::size_t captured = 0;
    if (!reader.header(utc_s, captured) || !reader.data(captured, frame)) {
      throw std::runtime_error(path_ + ": byte " + std::to_string(at) +
                               ": cannot be read again (the file changed since vwsim view "
                               "started)");
    }
    at += kRecordHeaderBytes + captured;
    const auto [payload, payload_bytes] = udp_payload(frame.data(), frame.size(), link_type_);
    const auto m = payload ? read_cat240(payload, payload_bytes) : std::nullopt;
    if (!m || m->message_type != 2) continue;
    const auto spoke = static_cast<std::size_t>(spoke_of(m->start_azimuth, geometry_.azimuths));
    std::uint8_t* row = cells.data() + spoke * range_cells;
    for (std::uint32_t i = 0; i < m->cell_count; ++i) {
      const std::size_t cell = m->start_range_cell + i;
      if (cell < range_cells) row[cell] = cat240_cell(*m, i);
    }
  }
  return cells;
}

}  // namespace vw::web

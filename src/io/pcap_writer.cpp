#include "io/pcap_writer.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vw::io {
namespace {

void put_le16(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFFu));
  out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFFu));
}
void put_le32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put_le16(out, v & 0xFFFFu);
  put_le16(out, v >> 16);
}
void put_be16(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFFu));
  out.push_back(static_cast<std::uint8_t>(v & 0xFFu));
}
void put_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put_be16(out, v >> 16);
  put_be16(out, v & 0xFFFFu);
}

bool is_multicast(std::uint32_t address) { return (address >> 28) == 0xE; }

// Ethernet MAC of an IPv4 host: locally administered 02:00 + the address; multicast groups map
// to 01:00:5e + the low 23 bits (RFC 1112).
std::array<std::uint8_t, 6> mac_of(std::uint32_t address) {
  if (is_multicast(address)) {
    return {0x01,
            0x00,
            0x5E,
            static_cast<std::uint8_t>((address >> 16) & 0x7Fu),
            static_cast<std::uint8_t>((address >> 8) & 0xFFu),
            static_cast<std::uint8_t>(address & 0xFFu)};
  }
  return {0x02,
          0x00,
          static_cast<std::uint8_t>(address >> 24),
          static_cast<std::uint8_t>((address >> 16) & 0xFFu),
          static_cast<std::uint8_t>((address >> 8) & 0xFFu),
          static_cast<std::uint8_t>(address & 0xFFu)};
}

}  // namespace

std::uint32_t parse_ipv4(const std::string& text) {
  std::uint32_t address = 0;
  int parts = 0;
  std::size_t i = 0;
  while (parts < 4) {
    std::size_t digits = 0;
    std::uint32_t value = 0;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9' && digits < 4) {
      value = value * 10 + static_cast<std::uint32_t>(text[i] - '0');
      ++i;
      ++digits;
    }
    if (digits == 0 || digits > 3 || value > 255) break;
    address = (address << 8) | value;
    ++parts;
    if (parts < 4) {
      if (i >= text.size() || text[i] != '.') break;
      ++i;
    }
  }
  if (parts != 4 || i != text.size()) {
    throw std::invalid_argument("'" + text + "' is not a dotted-quad IPv4 address");
  }
  return address;
}

std::string format_ipv4(std::uint32_t a) {
  return std::to_string(a >> 24) + "." + std::to_string((a >> 16) & 0xFFu) + "." +
         std::to_string((a >> 8) & 0xFFu) + "." + std::to_string(a & 0xFFu);
}

std::uint16_t ipv4_header_checksum(std::span<const std::uint8_t> header) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i + 1 < header.size(); i += 2) {
    sum += static_cast<std::uint32_t>(header[i] << 8 | header[i + 1]);
  }
  if (header.size() % 2 != 0) sum += static_cast<std::uint32_t>(header.back() << 8);
  while (sum >> 16) sum = (sum & 0xFFFFu) + (sum >> 16);
  return static_cast<std::uint16_t>(~sum & 0xFFFFu);
}

std::vector<std::uint8_t> build_udp_ipv4_packet(Ipv4Endpoint source, Ipv4Endpoint destination,
                                                std::span<const std::uint8_t> payload,
                                                std::uint16_t identification, std::uint8_t ttl) {
  if (payload.size() > kMaxUdpPayloadSize) {
    throw std::invalid_argument("UDP payload of " + std::to_string(payload.size()) +
                                " octets exceeds the IPv4 limit of " +
                                std::to_string(kMaxUdpPayloadSize));
  }
  const auto udp_length = static_cast<std::uint32_t>(kUdpHeaderSize + payload.size());
  const auto total_length = static_cast<std::uint32_t>(kIpv4HeaderSize + udp_length);
  std::vector<std::uint8_t> out;
  out.reserve(total_length);
  out.push_back(0x45);  // version 4, IHL 5 words
  out.push_back(0x00);  // DSCP/ECN
  put_be16(out, total_length);
  put_be16(out, identification);
  put_be16(out, 0);  // flags, fragment offset
  out.push_back(ttl);
  out.push_back(17);  // UDP
  put_be16(out, 0);   // checksum, filled below
  put_be32(out, source.address);
  put_be32(out, destination.address);
  const std::uint16_t checksum = ipv4_header_checksum(std::span(out.data(), kIpv4HeaderSize));
  out[10] = static_cast<std::uint8_t>(checksum >> 8);
  out[11] = static_cast<std::uint8_t>(checksum & 0xFFu);
  put_be16(out, source.port);
  put_be16(out, destination.port);
  put_be16(out, udp_length);
  put_be16(out, 0);  // UDP checksum not computed (RFC 768, IPv4)
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

PcapWriter::PcapWriter(const std::string& path, PcapWriterOptions options)
    : path_(path), options_(options), file_(std::make_unique<OutputFile>(path)) {
  std::vector<std::uint8_t> header;
  header.reserve(kPcapGlobalHeaderSize);
  put_le32(header, kPcapMagic);
  put_le16(header, 2);  // version major
  put_le16(header, 4);  // version minor
  put_le32(header, 0);  // thiszone: timestamps are UTC
  put_le32(header, 0);  // sigfigs
  put_le32(header, options_.snaplen);
  put_le32(header, static_cast<std::uint32_t>(options_.link_type));
  write_bytes(header.data(), header.size());
}

PcapWriter::~PcapWriter() {
  if (!file_) return;
  try {
    file_->close();  // renamed now only outside a run; a run renames its files when complete
  } catch (const OutputError&) {
    // Already unwinding or never checked: the file stays PATH.partial.
  }
}
PcapWriter::PcapWriter(PcapWriter&&) noexcept = default;
PcapWriter& PcapWriter::operator=(PcapWriter&&) noexcept = default;

void PcapWriter::write_bytes(const void* data, std::size_t size) {
  if (!file_) throw std::runtime_error("pcap file '" + path_ + "' is closed");
  file_->write(data, size);
}

void PcapWriter::write_udp(PcapTimestamp time, Ipv4Endpoint source, Ipv4Endpoint destination,
                           std::span<const std::uint8_t> payload) {
  if (!file_) throw std::runtime_error("pcap file '" + path_ + "' is closed");
  const std::vector<std::uint8_t> ip =
      build_udp_ipv4_packet(source, destination, payload, next_identification_, options_.ttl);
  std::vector<std::uint8_t> frame;
  frame.reserve(kPcapRecordHeaderSize + kEthernetHeaderSize + ip.size());
  const std::uint32_t seconds = time.seconds + time.microseconds / 1000000u;
  const std::uint32_t microseconds = time.microseconds % 1000000u;
  const std::size_t link_size =
      options_.link_type == PcapLinkType::kEthernet ? kEthernetHeaderSize : 0;
  const auto orig_len = static_cast<std::uint32_t>(link_size + ip.size());
  const std::uint32_t incl_len = std::min(orig_len, options_.snaplen);
  put_le32(frame, seconds);
  put_le32(frame, microseconds);
  put_le32(frame, incl_len);
  put_le32(frame, orig_len);
  if (link_size != 0) {
    const auto dst_mac = mac_of(destination.address);
    const auto src_mac = mac_of(source.address);
    frame.insert(frame.end(), dst_mac.begin(), dst_mac.end());
    frame.insert(frame.end(), src_mac.begin(), src_mac.end());
    put_be16(frame, 0x0800);  // EtherType IPv4
  }
  frame.insert(frame.end(), ip.begin(), ip.end());
  frame.resize(kPcapRecordHeaderSize + incl_len);
  write_bytes(frame.data(), frame.size());
  ++packets_written_;
  ++next_identification_;
}

void PcapWriter::flush() {
  if (file_) file_->flush();
}

void PcapWriter::close() {
  if (!file_) return;
  const std::unique_ptr<OutputFile> f = std::move(file_);
  f->close();
}

}  // namespace vw::io

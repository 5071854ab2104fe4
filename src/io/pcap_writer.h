#pragma once
// Classic libpcap capture files of UDP/IPv4 datagrams, so an emitted stream (e.g. ASTERIX CAT240
// on port 8600) can be checked with tshark and replayed. Timestamps come from the caller
// (simulation time), so the same run writes the same file byte for byte.
//
// File layout: global header (magic 0xa1b2c3d4, version 2.4, thiszone 0, sigfigs 0, snaplen,
// link type), then per packet a 16-octet record header (ts_sec, ts_usec, incl_len, orig_len) and
// the frame. All header fields are written little-endian (magic on disk: d4 c3 b2 a1), whatever
// the host. Frames: IPv4 header (20 octets, no options, DF clear, TTL given, checksum computed)
// + UDP header (checksum 0 = "not computed", allowed for IPv4) + payload, optionally behind an
// Ethernet II header (made-up locally administered MACs; IPv4 multicast maps to 01:00:5e:..).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/output_file.h"

namespace vw::io {

// An IPv4 address in host byte order plus a UDP port.
struct Ipv4Endpoint {
  std::uint32_t address = 0x7F000001;  // 127.0.0.1
  std::uint16_t port = 0;
};

// "a.b.c.d" -> host-order address; throws std::invalid_argument naming the text when malformed.
std::uint32_t parse_ipv4(const std::string& dotted_quad);
std::string format_ipv4(std::uint32_t address);

enum class PcapLinkType : std::uint32_t {
  kEthernet = 1,  // LINKTYPE_ETHERNET
  kRawIpv4 = 101  // LINKTYPE_RAW: frames start with the IPv4 header
};

inline constexpr std::uint32_t kPcapMagic = 0xA1B2C3D4;  // microsecond timestamps
inline constexpr std::size_t kPcapGlobalHeaderSize = 24;
inline constexpr std::size_t kPcapRecordHeaderSize = 16;
inline constexpr std::size_t kEthernetHeaderSize = 14;
inline constexpr std::size_t kIpv4HeaderSize = 20;
inline constexpr std::size_t kUdpHeaderSize = 8;
inline constexpr std::size_t kMaxUdpPayloadSize = 65535 - kIpv4HeaderSize - kUdpHeaderSize;

// RFC 791 header checksum: one's complement of the one's complement sum of 16-bit words. Over a
// header whose checksum field holds the right value it returns 0.
std::uint16_t ipv4_header_checksum(std::span<const std::uint8_t> header);

// IPv4 + UDP + payload. Throws std::invalid_argument when the payload exceeds kMaxUdpPayloadSize.
std::vector<std::uint8_t> build_udp_ipv4_packet(Ipv4Endpoint source, Ipv4Endpoint destination,
                                                std::span<const std::uint8_t> payload,
                                                std::uint16_t identification = 0,
                                                std::uint8_t ttl = 64);

struct PcapTimestamp {
  std::uint32_t seconds = 0;       // since the Unix epoch
  std::uint32_t microseconds = 0;  // 0..999999 (larger values carry into seconds)
};

struct PcapWriterOptions {
  PcapLinkType link_type = PcapLinkType::kEthernet;
  std::uint32_t snaplen = 65535;  // frames longer than this are truncated in the file
  std::uint8_t ttl = 64;
};

class PcapWriter {
 public:
  // Creates (truncates) `path` as an output file (io/output_file.h: PATH.partial until renamed)
  // and writes the global header. Throws OutputError naming the file when it cannot be written.
  explicit PcapWriter(const std::string& path, PcapWriterOptions options = {});
  // Closes like close(), but a failed write leaves PATH.partial without an exception (call close()
  // to see errors).
  ~PcapWriter();
  PcapWriter(PcapWriter&&) noexcept;
  PcapWriter& operator=(PcapWriter&&) noexcept;
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  // One UDP datagram. IPv4 identification counts up per packet from 0. Throws OutputError on a
  // write error, std::runtime_error when closed; std::invalid_argument when too large.
  void write_udp(PcapTimestamp time, Ipv4Endpoint source, Ipv4Endpoint destination,
                 std::span<const std::uint8_t> payload);
  void flush();
  // Flushes and closes; further writes throw. Idempotent.
  void close();
  bool is_open() const { return file_ != nullptr; }
  std::uint64_t packets_written() const { return packets_written_; }
  const std::string& path() const { return path_; }

 private:
  void write_bytes(const void* data, std::size_t size);

  std::string path_;
  PcapWriterOptions options_;
  std::unique_ptr<OutputFile> file_;
  std::uint64_t packets_written_ = 0;
  std::uint16_t next_identification_ = 0;
};

}  // namespace vw::io

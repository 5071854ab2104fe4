#pragma once
// A small radar's CAT240 pcap written as the run writes it (radar_system.cpp: a video summary
// opening each revolution, one video message per spoke, io::PcapWriter), for the tests of
// vwsim view's replay: 16 spokes of 40 cells of 25 m, one revolution every 2 s.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "../temp_path.h"
#include "io/pcap_writer.h"
#include "protocols/asterix_cat240.h"

namespace vw::web::test_pcap {

namespace cat = protocols::cat240;

constexpr int kAzimuths = 16;
constexpr int kCells = 40;
constexpr double kPeriodS = 2.0;
constexpr double kStartUtcS = 1781078400.0;

// A recognisable cell value for every spoke, cell and revolution.
inline std::uint8_t cell_value(int revolution, int spoke, int cell) {
  return static_cast<std::uint8_t>((revolution * 31 + spoke * 7 + cell) % 251);
}

inline double spoke_utc_s(int revolution, int spoke) {
  return kStartUtcS + (revolution + (spoke + 0.5) / kAzimuths) * kPeriodS;
}

// `spokes` spokes from the start of revolution 0, as radar_system.cpp writes them.
// Spokes [lost_from, lost_to) are not sent (a radar failure: docs/radar.md, no datagram then).
inline std::string write_pcap(const std::string& name, int spokes, int lost_from = -1,
                              int lost_to = -1) {
  const std::string path = vw::test::process_temp_path(name).string();
  io::PcapWriter pcap(path);
  std::uint32_t sequence = 0;
  auto send = [&](double utc, const std::vector<std::uint8_t>& d) {
    const double whole = std::floor(utc);
    pcap.write_udp({static_cast<std::uint32_t>(whole),
                    static_cast<std::uint32_t>(std::lround((utc - whole) * 1e6))},
                   {0x7F000001, 40000}, {0x7F000001, 8600}, d);
  };
  for (int n = 0; n < spokes; ++n) {
    if (n >= lost_from && n < lost_to) continue;
    const int rev = n / kAzimuths, s = n % kAzimuths;
    const double utc = spoke_utc_s(rev, s);
    if (s == 0) {
      send(utc, cat::encode_video_summary(
                    {{1, 1}, "Virtual Waterway radar west; X band; 16 ACP; 40 cells", 0.0}));
    }
    cat::Spoke spoke;
    spoke.source = {1, 1};
    spoke.start_azimuth = cat::azimuth_from_acp(static_cast<std::uint32_t>(s), kAzimuths);
    spoke.end_azimuth = cat::azimuth_from_acp(static_cast<std::uint32_t>(s + 1), kAzimuths);
    spoke.cell_duration =
        cat::cell_duration_from_s(2.0 * 25.0 / 299792458.0, cat::CellDurationUnit::kFemtoseconds);
    spoke.cell_duration_unit = cat::CellDurationUnit::kFemtoseconds;
    std::vector<std::uint8_t> cells(kCells);
    for (int k = 0; k < kCells; ++k) cells[static_cast<std::size_t>(k)] = cell_value(rev, s, k);
    spoke.cells = cells;
    const auto encoded = cat::encode_video(spoke, sequence);
    sequence = encoded.next_sequence_id;
    for (const auto& d : encoded.datagrams) send(utc, d);
  }
  pcap.close();
  return path;
}

}  // namespace vw::web::test_pcap

#include "score/track_file_reader.h"

#include <fstream>
#include <stdexcept>

namespace vw::score {

TrackFile read_track_file(const std::string& path, const TrackReadContext& context) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the tracks file");
  char head[64] = {};
  in.read(head, sizeof head);
  const std::string start(head, static_cast<std::size_t>(in.gcount()));
  if (start.size() >= 4) {
    const auto b = [&](std::size_t i) { return static_cast<unsigned char>(start[i]); };
    const std::uint32_t magic =
        static_cast<std::uint32_t>(b(0)) << 24 | b(1) << 16 | b(2) << 8 | b(3);
    if (magic == 0xa1b2c3d4 || magic == 0xd4c3b2a1 || magic == 0xa1b23c4d || magic == 0x4d3cb2a1)
      return read_asterix_pcap(path, context);
    if (magic == 0x0a0d0d0a)
      throw std::runtime_error(path +
                               ": a pcapng file; vwsim score reads classic pcap (convert "
                               "with `editcap -F pcap IN OUT`)");
  }
  const std::size_t first_char = start.find_first_not_of(" \t\r\n");
  if (first_char != std::string::npos) {
    const char c = start[first_char];
    // NMEA: "$RATTM..." or our log's "2026-06-10T08:00:00.000Z $RATTM...".
    const std::size_t space = start.find(' ');
    if (c == '$' || c == '!' ||
        (space != std::string::npos && space + 1 < start.size() && start[space - 1] == 'Z' &&
         (start[space + 1] == '$' || start[space + 1] == '!')))
      return read_nmea_tracks(path, context);
    const std::size_t eol = start.find('\n');
    const std::string first_line = start.substr(0, eol);
    if (first_line.find("t_s") != std::string::npos && first_line.find(',') != std::string::npos)
      return read_track_csv(path);
  }
  throw std::runtime_error(path +
                           ": unknown tracks format: not a pcap (ASTERIX CAT010/CAT062), not NMEA "
                           "TTM/TLL sentences and not a CSV with a t_s,id,... header "
                           "(docs/score.md lists the formats)");
}

}  // namespace vw::score

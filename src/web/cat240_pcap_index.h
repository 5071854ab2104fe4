#pragma once
// A radar's CAT240 pcap as the run writes it (docs/radar.md §5: a video summary opens every
// revolution, one video message per spoke), indexed once for `vwsim view`: where each revolution
// starts and ends in the file and when its last spoke went out, so that showing the revolution
// complete at any time reads only that revolution's bytes (docs/web-station.md).
// A file cut short (the run was killed while writing it, a copy that broke off) is indexed up to
// the break: the revolutions before it replay, warning() names the file and the byte.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vw::web {

struct Cat240Revolution {
  std::uint64_t first_byte = 0;                // its first packet record
  std::uint64_t end_byte = 0;                  // one past its last
  double first_utc_s = 0.0, last_utc_s = 0.0;  // pcap time stamps of its first and last packet
  std::uint32_t spokes = 0;                    // video messages starting at range cell 0
};

struct Cat240Geometry {
  std::string radar_id;  // from the summary "Virtual Waterway radar ID; …" (else the file's stem)
  int azimuths = 0;      // spokes per revolution
  int range_cells = 0;
  int video_bits = 8;
  double cell_size_m = 0.0;
  double max_range_m = 0.0;
  double rotation_period_s = 0.0;  // from the revolutions' starts
};

class Cat240PcapIndex {
 public:
  // Throws std::runtime_error naming the file (and byte) when it is not a classic pcap or has no
  // CAT240 video in it.
  explicit Cat240PcapIndex(std::string path);

  const std::string& path() const { return path_; }
  const Cat240Geometry& geometry() const { return geometry_; }
  // The complete revolutions, in time order (one cut off by the run's end or the break is not).
  const std::vector<Cat240Revolution>& revolutions() const { return revolutions_; }
  // "FILE: cut short at byte N (packet K: …): M complete revolutions replayed"; none when whole.
  const std::optional<std::string>& warning() const { return warning_; }
  // The latest revolution whose last spoke went out at or before utc_s.
  std::optional<std::size_t> complete_at(double utc_s) const;
  // Revolution k's cells, azimuths × range_cells (spoke s from true north), 0 where no spoke
  // came; at most 8 bits a cell (the video's depth). Throws std::runtime_error when the file
  // changed since it was indexed.
  std::vector<std::uint8_t> cells_of(std::size_t k) const;

 private:
  std::string path_;
  Cat240Geometry geometry_;
  std::vector<Cat240Revolution> revolutions_;
  std::optional<std::string> warning_;
  bool swapped_ = false;      // the file's byte order is not this reader's (big-endian file)
  bool nanoseconds_ = false;  // time stamps in ns
  std::uint32_t link_type_ = 1;
};

}  // namespace vw::web

#pragma once
// One report of a system under test's track: where a track number was at a time, as read from a
// tracks file (CSV, NMEA TTM/TLL, ASTERIX CAT010/CAT062). Positions are geographic or, for runs
// without a geo-reference, metres in the network frame.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace vw::score {

struct TrackSample {
  double t_s = 0.0;      // simulation time (UTC − the scenario's start_utc)
  std::string track_id;  // file-unique: the reader prefixes source and track number
  bool geographic = true;
  double lat_deg = 0.0, lon_deg = 0.0;  // when geographic
  double x_m = 0.0, y_m = 0.0;          // when not
  bool has_velocity = false;
  double sog_mps = 0.0, cog_deg = 0.0;  // over ground, true course
  std::optional<std::uint32_t> mmsi;
  // Only for TTM without own-ship position yet: range and true bearing from the own ship.
  std::optional<double> range_m, bearing_deg;
};

// Where a tracks file stopped being readable (a truncated pcap, a cut-off line).
struct PartialRead {
  std::string file;
  std::string where;  // "byte 12345 (packet 17)" or "line 99"
};

struct TrackFile {
  std::string file;
  std::string format;  // "csv", "nmea", "pcap"
  std::vector<TrackSample> samples;
  std::vector<std::string> warnings;
  std::optional<PartialRead> partial;
  std::set<std::pair<int, int>> cat010_sources;  // (SAC, SIC) of the CAT010 track reports
};

}  // namespace vw::score

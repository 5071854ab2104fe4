#pragma once
// Reads a system under test's tracks (docs/score.md §Track files): the format from the file's
// first bytes — a pcap (ASTERIX CAT010 / CAT062 over UDP), NMEA 0183 TTM/TLL sentences (bare or
// behind the "YYYY-MM-DDThh:mm:ss.sssZ " stamp of our logs), or a CSV whose header has
// t_s, id and lat_deg/lon_deg (or x_m/y_m).
#include <map>
#include <string>
#include <utility>

#include "core/geodesy.h"
#include "score/track_sample.h"

namespace vw::score {

struct TrackReadContext {
  double start_utc_s = 1781078400.0;  // the scenario's start_utc: UTC of simulation time 0
  // Radar positions by (SAC, SIC), for CAT010 positions given relative to the radar (040, 042).
  std::map<std::pair<int, int>, core::GeoPoint> radar_sites;
};

// Throws std::runtime_error naming the file (and line or byte) when the format is unknown or a
// CSV is malformed; a file cut short is read up to the break and says where (TrackFile::partial).
TrackFile read_track_file(const std::string& path, const TrackReadContext& context);

TrackFile read_track_csv(const std::string& path);
TrackFile read_nmea_tracks(const std::string& path, const TrackReadContext& context);
TrackFile read_asterix_pcap(const std::string& path, const TrackReadContext& context);

}  // namespace vw::score

#pragma once
// The "processing" key of a radar (docs/radar-processing.md): how plots are made (from the
// radar's own video or drawn from the truth), how they are tracked, and where plots and tracks
// go. A radar without the key has no processing and its outputs are those of docs/radar.md.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace vw::radar {

enum class ProcessingMode { kNone, kVideo, kModel };

// Cell-averaging CFAR over range: a cell is detected when its power exceeds the mean of the
// training cells either side (guard cells left out) by threshold_db.
struct CfarSettings {
  int guard_cells = 2;      // each side
  int training_cells = 16;  // each side
  double threshold_db = 13.0;
};

// Detected cells joined into plots across adjacent spokes.
struct ClusterSettings {
  int min_cells = 4;  // smaller clusters are dropped (single noise spikes)
  // A target is spread over the beam width Θ in azimuth; clutter spikes that change from spoke
  // to spoke are not: clusters narrower than this fraction of Θ are dropped.
  double min_beam_fraction = 0.5;
  double min_range_m = 0;     // plots nearer than this are dropped (a ship radar's own hull)
  int max_cells = 4000;       // larger ones are area echoes (coast, rain), dropped
  double max_extent_m = 400;  // longer in range or across than this: dropped as area echo
};

// Cells over charted land, widened by margins, blanked before the CFAR detector (land_mask.h).
struct LandMaskSettings {
  bool enabled = true;
  double margin_m = 50;               // each side in range: c·τ/2 and the cell a coast straddles
  double azimuth_margin_beams = 0.5;  // each side in azimuth, in horizontal beam widths Θ
  bool structures = true;             // also shore constructions (piers, quays) and bridges
};

// Plots at charted point objects (buoys, beacons, lights, piles, platforms of the world file)
// dropped before tracking (fixed_target_mask.h): a window from margin_m before the object to
// c·τ/2 + margin_m behind it in range, ± azimuth_margin_beams × Θ in azimuth.
struct FixedTargetSettings {
  bool enabled = true;
  double margin_m = 50;             // in range, each side of the echo (before it, behind its pulse)
  double azimuth_margin_beams = 1;  // each side in azimuth, in horizontal beam widths Θ
};

// Plots drawn from the truth (no video).
struct ModelSettings {
  double false_alarm_probability = 1e-6;          // per resolution cell and scan, in noise
  double clutter_false_alarm_probability = 1e-4;  // per cell where sea clutter exceeds noise
};

struct TrackerSettings {
  double acceleration_sigma_mps2 = 0.05;  // σ_a of the white-noise acceleration (q = σ_a²)
  double gate_chi2 = 13.8;                // 2 degrees of freedom, P = 0.999
  double initial_speed_sigma_mps = 8.0;   // velocity σ of a new track (unknown velocity)
  int confirm_hits = 3;                   // M of N: M plots …
  int confirm_scans = 4;                  // … within N revolutions confirm a track
  int delete_misses = 3;                  // revolutions without a plot delete a track
};

struct ProcessingOutputConfig {
  bool udp = true;
  std::string udp_host = "127.0.0.1";
  std::uint16_t udp_port = 8610;
  std::uint16_t source_port = 0;  // 0: 41000 + radar index
  std::string pcap_file;          // CAT010; "" = none
  std::string tracks_csv;         // "" = none
  std::string nmea_log;           // ship radars: TTM/TLL; "" = none
  bool nmea_udp = false;          // TTM/TLL datagrams, one sentence each
  std::string nmea_udp_host = "127.0.0.1";
  std::uint16_t nmea_udp_port = 10110;  // the NMEA-over-UDP convention (OpenCPN, gpsd)
  std::string nmea_udp_bind_address = "127.0.0.1";
  bool send_plots = true;  // CAT010 plot reports (tracks are always sent)
};

struct ProcessingConfig {
  ProcessingMode mode = ProcessingMode::kNone;
  CfarSettings cfar;
  ClusterSettings cluster;
  LandMaskSettings land_mask;
  FixedTargetSettings fixed_targets;
  ModelSettings model;
  TrackerSettings tracker;
  ProcessingOutputConfig output;
};

// Reads `j` found at `path` of `file`; throws core::ConfigError naming both for a bad value.
ProcessingConfig read_processing_config(const nlohmann::json& j, const std::string& file,
                                        const std::string& path);

}  // namespace vw::radar

#pragma once
// Scores tracks against the truth (docs/score.md): per time step of the truth (every output
// step, or every `step_s`), each track's position interpolated to that time, tracks associated
// with truths (gated optimal assignment, then left-over tracks to their nearest truth within
// the gate), and the SIAP measures, GOSPA and OSPA accumulated over steps.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "score/coverage.h"
#include "score/track_sample.h"
#include "score/truth_table.h"

namespace vw::score {

struct ScoreOptions {
  double gate_m = 250.0;            // SIAP association gate
  double gospa_c_m = 250.0;         // GOSPA / OSPA cut-off
  double gospa_p = 1.0;             // GOSPA / OSPA order
  double switch_penalty_m = 250.0;  // GOSPA switching penalty γ (0: none)
  double max_gap_s = 15.0;          // longest gap between two reports a track is interpolated over
  double hold_s = 0.0;              // how long after its last report a track still counts
                                    // (dead-reckoned with its velocity when it has one)
  double step_s = 0.0;              // 0: every truth output step
  CoverageSpec coverage;
  std::map<std::string, std::uint32_t> mmsi_of_vessel;  // truth MMSI overrides (id → MMSI)
  std::string own_ship_id;  // the vessel whose ARPA gave TTM range/bearing targets
};

// Sums over the time steps (and the truths) of one table: all truths, one vessel type or one
// area. Spuriousness is defined only where false tracks can be placed (all, areas).
struct SiapSums {
  double truth_steps = 0;           // ΣJ
  double tracked_truth_steps = 0;   // ΣJT
  double assigned_track_steps = 0;  // ΣNA
  double track_steps = 0;           // ΣN
  double false_track_steps = 0;     // Σ(N − NA)
  bool has_false_tracks = true;
  double position_error_sum_m = 0;
  double velocity_error_sum_mps = 0;
  double velocity_pairs = 0;
  double id_correct = 0, id_incorrect = 0, id_unknown = 0;
  // per-truth figures (all and vessel-type tables only)
  bool has_truth_figures = true;
  long truths = 0;
  double truth_time_s = 0;           // ΣT
  double tracked_time_s = 0;         // ΣTT
  double track_number_changes = 0;   // Σ(NU − 1)
  double longest_segment_sum_s = 0;  // ΣTL
  std::vector<double> latencies_s;   // truths that were tracked
  long never_tracked = 0;
};

struct StepScore {
  double t_s = 0.0;
  int truths = 0, truths_tracked = 0, tracks = 0, tracks_assigned = 0;
  double position_error_sum_m = 0.0;
  double gospa_m = 0.0, gospa_localisation = 0.0, gospa_missed = 0.0, gospa_false = 0.0,
         gospa_switches = 0.0;  // the parts are counts / sums before the 1/p power
  double ospa_m = 0.0;
};

struct ScoreResult {
  std::vector<StepScore> steps;
  double step_s = 0.0;
  SiapSums all;
  std::map<std::string, SiapSums> by_type;
  std::map<std::string, SiapSums> by_area;
  long tracks_read = 0;
  long samples_used = 0;
  std::vector<std::string> warnings;
};

// `files` were read by read_track_file; their positions must be geographic when the truth is.
ScoreResult score_tracks(const TruthTable& truth, const std::vector<TrackFile>& files,
                         const ScoreOptions& options);

// The MMSI vwsim's AIS gives a vessel by default (ais/ais_static_data.h: 211 and six digits
// of a hash of the id).
std::uint32_t default_mmsi(const std::string& vessel_id);

}  // namespace vw::score

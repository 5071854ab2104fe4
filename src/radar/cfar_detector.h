#pragma once
// Cell-averaging CFAR along one spoke (docs/radar-processing.md §2): the video counts are turned
// back into power over the receiver's log law, and a cell is detected when its power exceeds
// the mean power of the training cells on both sides (guard cells next to it left out) by the
// threshold factor α = 10^(threshold_db/10). At the ends of the spoke the side that exists is
// used alone.
#include <cstdint>
#include <limits>
#include <vector>

#include "radar/cfar_screen.h"
#include "radar/radar_processing_config.h"

namespace vw::radar {

struct CellDetection {
  int cell = 0;
  float power = 0;   // linear, relative to the power of count 0
  double ratio = 0;  // power / CFAR mean (its dB value: ratio_db)
};

// A detection's ratio in dB as the plots report it: float(10·log10(ratio)).
float ratio_db(double ratio);

// The largest ratio_db over a set of detections, with one log10 for the whole set instead of
// one per detection: the largest ratio is kept, and a ratio within 10⁻⁹ of it (relative) that is
// not equal to it has its dB value taken when it comes (log10 is accurate to a few units in the
// last place, so a ratio further below the largest cannot give a larger dB value; the nearer
// ones are looked at).
class PeakRatio {
 public:
  void add(double ratio);
  void add(const PeakRatio& other);
  // The largest ratio_db added, and `floor_db` when larger (or nothing was added).
  float db(float floor_db) const;

 private:
  double ratio_ = 0;                                         // the largest ratio added (0: none)
  float near_db_ = -std::numeric_limits<float>::infinity();  // of the near ones looked at
};

class CfarDetector {
 public:
  // counts_per_db: the receiver's log law (RadarParameters::counts_per_db), video_bits its depth.
  // `level`: the vector instructions of the count screen (a test chooses; the detections do not
  // depend on it).
  CfarDetector(const CfarSettings& settings, double counts_per_db, int video_bits,
               SimdLevel level = best_simd_level());
  // Appends the detected cells of one spoke (ascending cell) to `out` (not cleared); the
  // `blanked` cells count as 0 (the land mask, applied on the detector's own copy).
  void detect(const std::uint8_t* counts, int cells, std::vector<CellDetection>& out,
              std::span<const CellRun> blanked = {});
  const CfarSettings& settings() const { return s_; }

 private:
  // The training sums as a running sum in doubles over [span0, span1): the definition, used
  // when the exact integer sums could differ from it.
  void detect_summing_doubles(const std::uint8_t* counts, int cells, int first, int last, int span0,
                              int span1, std::vector<CellDetection>& out);
  CfarSettings s_;
  double alpha_;
  int min_count_ = 0;  // lowest count whose power exceeds α × the power of count 0
  std::vector<float> power_of_count_;
  std::vector<double> prefix_;  // running sum of the spoke's powers
  std::vector<float> power_;
  std::vector<std::int64_t> fixed_of_count_;  // power in units of 2⁻²³ (exact)
  std::int64_t max_fixed_ = 0;
  bool exact_sums_ = false;  // every power is a whole number of units
  CfarScreen screen_;
  std::vector<std::int64_t> fixed_prefix_;
  std::vector<CellDetection> kept_;  // the screened cells' outcomes, detected ones first
};

}  // namespace vw::radar

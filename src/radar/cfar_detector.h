#pragma once
// Cell-averaging CFAR along one spoke (docs/radar-processing.md §2): the video counts are turned
// back into power over the receiver's log law, and a cell is detected when its power exceeds
// the mean power of the training cells on both sides (guard cells next to it left out) by the
// threshold factor α = 10^(threshold_db/10). At the ends of the spoke the side that exists is
// used alone.
#include <cstdint>
#include <vector>

#include "radar/cfar_screen.h"
#include "radar/radar_processing_config.h"

namespace vw::radar {

struct CellDetection {
  int cell = 0;
  float power = 0;     // linear, relative to the power of count 0
  float ratio_db = 0;  // over the CFAR mean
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
};

}  // namespace vw::radar

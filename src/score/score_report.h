#pragma once
// Writes a score (docs/score.md §Outputs): score.json, score_over_time.csv and PNG plots.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "score/scorer.h"
#include "score/track_sample.h"

namespace vw::score {

struct ScoreInputs {
  std::string run_dir;
  std::string truth_file;
  std::vector<TrackFile> tracks;
  ScoreOptions options;
};

// The SIAP measures of one table; null where a ratio has nothing to divide by.
nlohmann::json siap_json(const SiapSums& sums);

nlohmann::json score_json(const ScoreInputs& inputs, const ScoreResult& result);

// Writes out_dir/score.json, score_over_time.csv and, when `plots`, score_over_time.png,
// gospa_ospa.png and position_error.png. Returns the files written.
std::vector<std::string> write_score(const ScoreInputs& inputs, const ScoreResult& result,
                                     const std::string& out_dir, bool plots);

}  // namespace vw::score

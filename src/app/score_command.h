#pragma once
// `vwsim score RUN_DIR --tracks FILE...`: scores a system under test's tracks against the run's
// truth and writes score.json, score_over_time.csv and plots (docs/score.md).
#include <string>
#include <vector>

namespace vw::app {

int score_command(const std::vector<std::string>& args);

}  // namespace vw::app

#pragma once
// `vwsim view RUN_DIR [--web PORT] [--scenario FILE]`: a finished run replayed in the browser
// station's page with a time slider (docs/web-station.md, "View a finished run"): its truth on
// the chart of its scenario, read-only.
#include <string>
#include <vector>

namespace vw::app {

int view_command(const std::vector<std::string>& args);

}  // namespace vw::app

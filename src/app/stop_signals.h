#pragma once
// SIGTERM, SIGINT and SIGHUP ask a run to stop after its current step (docs/faults.md): the
// step's outputs are flushed, summary.json says "complete": false and why, vwsim exits with
// 128 + the signal's number. A second such signal ends vwsim at once (the default action).
// SIGXFSZ is ignored, so that a file-size limit (ulimit -f) is a write error naming the file.
#include <atomic>

namespace vw::app {

void install_stop_signals();

// 0, or the number of the first stop signal received.
const std::atomic<int>& stop_signal();

}  // namespace vw::app

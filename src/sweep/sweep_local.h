#pragma once
// The local sweep backend: a pool of `vwsim run` processes, N at a time. A run that crashes or
// exceeds its timeout is marked and the others go on.
#include <vector>

#include "sweep/sweep_job.h"
#include "sweep/sweep_progress.h"

namespace vw::sweep {

// Runs every pending case; each run folder gets its exit_status. Returns false when the sweep
// was interrupted (the unfinished runs are then stopped and left for a resume).
bool run_sweep_locally(const std::vector<PendingRun>& runs, const BackendOptions& options,
                       SweepProgress& progress);

}  // namespace vw::sweep

#pragma once
// The Slurm sweep backend: the pending cases become one job array (sbatch), one array task per
// run calling `vwsim run` through a generated script; squeue tracks it, scontrol tells why a
// task left no result. The results land in the same run folders as with the local backend.
#include <string>
#include <vector>

#include "sweep/sweep_job.h"
#include "sweep/sweep_progress.h"
#include "sweep/sweep_spec.h"

namespace vw::sweep {

// Submits and tracks until every task ended. out_dir/slurm/ holds the script, the task list, the
// job id and the task logs. If the job of an earlier, interrupted call is still queued or
// running, it is tracked instead of submitting again. Throws std::runtime_error when sbatch
// fails (message includes sbatch's own). Returns false when interrupted (the job keeps running;
// the same command collects it later).
bool run_sweep_on_slurm(const std::vector<PendingRun>& runs, const std::string& out_dir,
                        const BackendOptions& options, const SlurmSettings& slurm,
                        SweepProgress& progress);

// An earlier job of this sweep that is still queued or running (its id), or "".
std::string active_slurm_job(const std::string& out_dir);
// Tracks that earlier job until it left the queue (false when interrupted).
bool wait_for_slurm_job(const std::string& job_id, const std::string& out_dir,
                        const SlurmSettings& slurm, SweepProgress& progress);

}  // namespace vw::sweep

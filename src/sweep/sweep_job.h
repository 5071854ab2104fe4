#pragma once
// What a sweep backend (local process pool, Slurm) needs to run the pending cases of a sweep.
#include <csignal>
#include <string>
#include <vector>

namespace vw::sweep {

// One case to run: `vwsim run SCENARIO_FILE --out DIR --quiet`.
struct PendingRun {
  std::string id;
  std::string dir;
  std::string scenario_file;
};

struct BackendOptions {
  std::string vwsim;  // absolute path of the vwsim program each run calls
  int jobs = 1;       // runs in parallel (Slurm: the array's throttle)
  double timeout_s = 3600.0;
  bool quiet = false;
};

// Ctrl-C / SIGTERM stop a sweep cleanly: running cases are stopped, finished ones kept.
void install_sweep_interrupt_handlers();
bool sweep_interrupted();

}  // namespace vw::sweep

#pragma once
// SUMO (or sumo-gui) as vwsim's child process for TraCI runs. The child is killed by the kernel
// when vwsim ends in any way, kill -9 included (Linux PR_SET_PDEATHSIG), so no `sumo
// --remote-port` is ever left behind; and ending the run stops and reaps it.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace vw::coupling {

class SumoProcess {
 public:
  // Starts `command` (program looked up in PATH, then its arguments). Must be called from a
  // thread that lives as long as the run (the kernel ties the child to the thread that forked
  // it): the main thread. Throws BackendError when the program cannot be started.
  explicit SumoProcess(const std::vector<std::string>& command);
  // stop(3 s).
  ~SumoProcess();
  SumoProcess(const SumoProcess&) = delete;
  SumoProcess& operator=(const SumoProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Whether the child still runs (reaps it when it has exited).
  bool running();
  // How it ended ("exit status 1", "killed by signal 9"), once it has.
  std::optional<std::string> ending() const { return ending_; }
  // Waits up to `seconds` for the child to exit by itself; true when it did.
  bool wait_for_exit(double seconds);
  // Gives the child `grace_s` to exit by itself, then SIGTERM, then SIGKILL; reaps it.
  void stop(double grace_s);

 private:
  void note_status(int status);

  pid_t pid_ = -1;
  std::optional<std::string> ending_;
};

}  // namespace vw::coupling

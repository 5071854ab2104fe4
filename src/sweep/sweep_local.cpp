#include "sweep/sweep_local.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <thread>

#include "sweep/sweep_results.h"

namespace vw::sweep {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) { g_interrupted = 1; }

using Clock = std::chrono::steady_clock;

struct Child {
  const PendingRun* run;
  Clock::time_point started;
  bool terminated = false;  // SIGTERM sent after the timeout
  Clock::time_point terminated_at;
};

pid_t start_run(const PendingRun& run, const std::string& vwsim) {
  const std::string out = run.dir + "/stdout.txt";
  const std::string err = run.dir + "/stderr.txt";
  std::filesystem::remove(run.dir + "/exit_status");
  const pid_t pid = fork();
  if (pid < 0)
    throw std::runtime_error(std::string("cannot start a run: fork: ") + std::strerror(errno));
  if (pid == 0) {
    // The child: outputs into its folder, then exec; nothing here may throw.
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o >= 0) dup2(o, STDOUT_FILENO);
    if (e >= 0) dup2(e, STDERR_FILENO);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const char* argv[] = {vwsim.c_str(), "run",           run.scenario_file.c_str(),
                          "--out",       run.dir.c_str(), "--quiet",
                          nullptr};
    execv(vwsim.c_str(), const_cast<char* const*>(argv));
    std::fprintf(stderr, "cannot execute %s: %s\n", vwsim.c_str(), std::strerror(errno));
    _exit(127);
  }
  return pid;
}

std::string describe(int status, bool timed_out) {
  if (timed_out) return "timeout";
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
  return "exit 1";
}

}  // namespace

void install_sweep_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool sweep_interrupted() { return g_interrupted != 0; }

bool run_sweep_locally(const std::vector<PendingRun>& runs, const BackendOptions& options,
                       SweepProgress& progress) {
  std::map<pid_t, Child> running;
  std::size_t next = 0, ok = 0, failed = 0;
  const auto timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_s));
  while (next < runs.size() || !running.empty()) {
    if (sweep_interrupted()) {
      for (auto& [pid, child] : running) kill(pid, SIGTERM);
      for (auto& [pid, child] : running) waitpid(pid, nullptr, 0);
      progress.finish();
      return false;
    }
    while (next < runs.size() &&
           running.size() < static_cast<std::size_t>(std::max(1, options.jobs))) {
      const pid_t pid = start_run(runs[next], options.vwsim);
      running.emplace(pid, Child{&runs[next], Clock::now(), false, {}});
      ++next;
    }
    // Reap every child that ended.
    int status = 0;
    pid_t pid = 0;
    while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const std::string exit_status = describe(status, it->second.terminated);
      write_exit_status(it->second.run->dir, exit_status);
      (exit_status == "exit 0" ? ok : failed) += 1;
      running.erase(it);
    }
    // Timeouts: SIGTERM first, SIGKILL 5 s later.
    const auto now = Clock::now();
    for (auto& [child_pid, child] : running) {
      if (!child.terminated && now - child.started > timeout) {
        kill(child_pid, SIGTERM);
        child.terminated = true;
        child.terminated_at = now;
      } else if (child.terminated && now - child.terminated_at > std::chrono::seconds(5)) {
        kill(child_pid, SIGKILL);
      }
    }
    progress.update(ok, failed, running.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  progress.finish();
  return true;
}

}  // namespace vw::sweep

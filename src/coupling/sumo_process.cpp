#include "coupling/sumo_process.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "coupling/traffic_backend.h"

namespace vw::coupling {
namespace {

// The program's path, as execvp would find it (looked up before fork: the child may only make
// async-signal-safe calls, the process has threads).
std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  throw BackendError("cannot start " + name + ": not found in PATH (install SUMO: README.md)");
}

}  // namespace

SumoProcess::SumoProcess(const std::vector<std::string>& command) {
  const std::string program = find_program(command.at(0));
  std::vector<char*> argv;
  for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // SUMO's progress messages (stdout) would mix with vwsim's; its errors (stderr) stay visible.
  const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    const int err = errno;
    ::close(null_fd);
    throw BackendError(std::string("cannot start SUMO: fork: ") + std::strerror(err));
  }
  if (pid_ == 0) {
    // The kernel kills SUMO when vwsim ends, however it ends; if vwsim already ended, give up.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    // Its own process group: a Ctrl-C in the terminal reaches vwsim, which ends the run (and
    // SUMO) in order, not SUMO in the middle of a step.
    ::setpgid(0, 0);
    sigset_t none;
    ::sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    for (const int s : {SIGTERM, SIGINT, SIGHUP, SIGPIPE}) ::signal(s, SIG_DFL);
    if (null_fd >= 0) ::dup2(null_fd, STDOUT_FILENO);
    ::close_range(3, ~0u, 0);  // vwsim's sockets and files are not SUMO's
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(null_fd);
}

SumoProcess::~SumoProcess() { stop(3.0); }  // SUMO ends by itself once its clients are gone

void SumoProcess::stop(double grace_s) {
  if (!running() || wait_for_exit(grace_s)) return;
  ::kill(pid_, SIGTERM);
  if (wait_for_exit(2.0)) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

void SumoProcess::note_status(int status) {
  if (WIFEXITED(status)) {
    ending_ = "exit status " + std::to_string(WEXITSTATUS(status));
  } else if (WIFSIGNALED(status)) {
    ending_ = "killed by signal " + std::to_string(WTERMSIG(status));
  } else {
    ending_ = "ended";
  }
}

bool SumoProcess::running() {
  if (ending_) return false;
  int status = 0;
  const pid_t got = ::waitpid(pid_, &status, WNOHANG);
  if (got == pid_) {
    note_status(status);
    return false;
  }
  if (got < 0 && errno == ECHILD) {
    ending_ = "ended (reaped elsewhere)";
    return false;
  }
  return true;
}

bool SumoProcess::wait_for_exit(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (running()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace vw::coupling

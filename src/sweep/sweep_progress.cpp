#include "sweep/sweep_progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace vw::sweep {

SweepProgress::SweepProgress(std::size_t total, std::size_t kept, bool quiet)
    : total_(total),
      kept_(kept),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void SweepProgress::update(std::size_t done_ok, std::size_t failed, std::size_t running) {
  if (quiet_) return;
  const std::size_t done = kept_ + done_ok + failed;
  // A terminal redraws in place on any change; a log file gets one line per finished run.
  if (done == last_done_ && (!tty_ || running == last_running_)) return;
  last_done_ = done;
  last_running_ = running;
  const int width = 30;
  const int filled = total_ ? static_cast<int>(width * done / total_) : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s[%s] %zu/%zu runs (%zu kept, %zu failed), %zu running, %.0f s%s",
               tty_ ? "\r" : "", bar.c_str(), done, total_, kept_, failed, running, elapsed_s,
               tty_ ? "  " : "\n");
  std::fflush(stderr);
}

void SweepProgress::finish() {
  if (!quiet_ && tty_) std::fputc('\n', stderr);
}

}  // namespace vw::sweep

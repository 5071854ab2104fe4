#pragma once
// The progress bar of a sweep on stderr: a bar redrawn in place on a terminal, one line per
// change otherwise (logs of batch systems are files).
#include <chrono>
#include <cstddef>

namespace vw::sweep {

class SweepProgress {
 public:
  // total: all cases; kept: finished ones found from an earlier run.
  SweepProgress(std::size_t total, std::size_t kept, bool quiet);
  void update(std::size_t done_ok, std::size_t failed, std::size_t running);
  void finish();

 private:
  std::size_t total_;
  std::size_t kept_;
  bool quiet_;
  bool tty_;
  std::size_t last_done_ = static_cast<std::size_t>(-1);
  std::size_t last_running_ = static_cast<std::size_t>(-1);
  std::chrono::steady_clock::time_point start_;
};

}  // namespace vw::sweep

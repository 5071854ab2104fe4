#include "scenario/real_time_priority.h"

#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace vw::scenario {
namespace {

// Touches this much stack so that its pages are resident (and, locked, stay so).
void prefault_stack() {
  constexpr std::size_t kStackBytes = 512 * 1024;
  unsigned char stack[kStackBytes];
  std::memset(stack, 0, sizeof stack);
  asm volatile("" : : "r"(stack) : "memory");  // the writes must not be optimised away
}

}  // namespace

RealTimeHost prepare_real_time_host(int fifo_priority) {
  RealTimeHost host;
  sched_param param{};
  param.sched_priority = std::clamp(fifo_priority, sched_get_priority_min(SCHED_FIFO),
                                    sched_get_priority_max(SCHED_FIFO));
  const int fifo_error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (fifo_error == 0) {
    host.fifo = true;
    host.fifo_priority = param.sched_priority;
    host.note = "SCHED_FIFO priority " + std::to_string(param.sched_priority);
  } else {
    host.note =
        std::string("normal scheduling (SCHED_FIFO refused: ") + std::strerror(fifo_error) + ")";
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    host.memory_locked = true;
    host.note += ", memory locked";
  } else {
    host.note += std::string(", memory not locked (mlockall: ") + std::strerror(errno) + ")";
  }
  // Keep freed memory in the process: no trimming back to the kernel, no mmap per allocation.
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_MAX, 0);
  prefault_stack();
  return host;
}

bool share_fifo_with(pthread_t thread, const RealTimeHost& host) {
  if (!host.fifo) return false;
  sched_param param{};
  param.sched_priority = host.fifo_priority;
  return pthread_setschedparam(thread, SCHED_FIFO, &param) == 0;
}

void release_real_time_host(const RealTimeHost& host) {
  if (host.fifo) {
    sched_param param{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
  }
  if (host.memory_locked) munlockall();
}

}  // namespace vw::scenario

#pragma once
// What a real-time run asks of the host so that the paced thread is not pre-empted or stalled
// (docs/scenario.md §"Real-time mode"):
//  - SCHED_FIFO for the calling thread (threads it starts later inherit it), so that other
//    processes' work never runs in front of a step; the pacer's spin is at most 3 ms a step,
//    and the kernel's real-time throttling still leaves the others 5 % of each core;
//  - mlockall(MCL_CURRENT | MCL_FUTURE), so that no page of ours is paged out or faulted in
//    lazily in the middle of a step; malloc keeps freed memory (no trimming, no mmap per
//    allocation), so steps do not fault in fresh pages over and over;
//  - a pre-faulted stack.
// Each is tried; what the host does not permit (no root, no CAP_SYS_NICE / CAP_IPC_LOCK, a
// container) is skipped, and the note says so (summary.json real_time.host).
#include <pthread.h>

#include <string>

namespace vw::scenario {

struct RealTimeHost {
  bool fifo = false;  // SCHED_FIFO granted
  int fifo_priority = 0;
  bool memory_locked = false;  // mlockall succeeded
  std::string note;            // what was granted and what was refused, and why
};

// Call on the thread that steps and paces the simulation, before it starts other threads.
RealTimeHost prepare_real_time_host(int fifo_priority = 50);

// The same SCHED_FIFO priority for a thread started before the host was prepared (the step
// worker, which the run loop owns from its start): without it, other processes' work runs in
// front of the half of each step that renders the radars and AIS. False when refused.
bool share_fifo_with(pthread_t thread, const RealTimeHost& host);

// Back to SCHED_OTHER and unlocked memory (tests; the end of a run in a longer-lived process).
void release_real_time_host(const RealTimeHost& host);

}  // namespace vw::scenario

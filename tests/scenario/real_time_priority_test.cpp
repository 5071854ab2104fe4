// The host preparation of real-time runs: what it reports is what the kernel granted, threads
// started afterwards inherit the real-time policy, one started before gets it when shared, and
// release undoes both.
#include "scenario/real_time_priority.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <condition_variable>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>

namespace {

int policy_of_this_thread(int* priority = nullptr) {
  int policy = -1;
  sched_param param{};
  pthread_getschedparam(pthread_self(), &policy, &param);
  if (priority) *priority = param.sched_priority;
  return policy;
}

long locked_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

}  // namespace

TEST(RealTimeHost, ReportsWhatTheKernelGrantedAndReleasesIt) {
  ASSERT_EQ(policy_of_this_thread(), SCHED_OTHER);
  const vw::scenario::RealTimeHost host = vw::scenario::prepare_real_time_host(10);
  int priority = 0;
  EXPECT_EQ(host.fifo, policy_of_this_thread(&priority) == SCHED_FIFO) << host.note;
  if (host.fifo) {
    EXPECT_EQ(priority, 10);
    EXPECT_NE(host.note.find("SCHED_FIFO priority 10"), std::string::npos) << host.note;
  } else {
    EXPECT_NE(host.note.find("SCHED_FIFO refused"), std::string::npos) << host.note;
  }
  EXPECT_EQ(host.memory_locked, locked_kib() > 0) << host.note;
  // A worker started later (pilots and models) runs under the same policy.
  int worker_policy = -1;
  std::thread([&] { worker_policy = policy_of_this_thread(); }).join();
  EXPECT_EQ(worker_policy, host.fifo ? SCHED_FIFO : SCHED_OTHER);

  vw::scenario::release_real_time_host(host);
  EXPECT_EQ(policy_of_this_thread(), SCHED_OTHER);
  EXPECT_EQ(locked_kib(), 0);
}

TEST(RealTimeHost, AThreadStartedBeforeGetsTheSamePolicyWhenShared) {
  // The run loop's step worker exists before the host is prepared: it does not inherit.
  std::mutex mutex;
  std::condition_variable asked;
  bool measure = false, measured = false;
  int worker_policy = -1, worker_priority = 0;
  std::thread worker([&] {
    std::unique_lock lock(mutex);
    asked.wait(lock, [&] { return measure; });
    worker_policy = policy_of_this_thread(&worker_priority);
    measured = true;
    asked.notify_all();
  });
  const vw::scenario::RealTimeHost host = vw::scenario::prepare_real_time_host(12);
  const bool shared = vw::scenario::share_fifo_with(worker.native_handle(), host);
  EXPECT_EQ(shared, host.fifo) << host.note;
  {
    std::unique_lock lock(mutex);
    measure = true;
    asked.notify_all();
    asked.wait(lock, [&] { return measured; });
  }
  worker.join();
  EXPECT_EQ(worker_policy, host.fifo ? SCHED_FIFO : SCHED_OTHER) << host.note;
  if (host.fifo) {
    EXPECT_EQ(worker_priority, 12);
  }
  vw::scenario::release_real_time_host(host);
}

#include "scenario/step_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

using vw::scenario::StepWorker;

TEST(StepWorker, RunsJobsOnAnotherThreadOneAfterTheOther) {
  StepWorker worker;
  const auto main_id = std::this_thread::get_id();
  std::thread::id job_id;
  int sum = 0;
  for (int k = 1; k <= 100; ++k) {
    worker.start([&, k] {
      job_id = std::this_thread::get_id();
      sum += k;
    });
    EXPECT_TRUE(worker.busy());
    worker.wait();
    EXPECT_FALSE(worker.busy());
  }
  EXPECT_EQ(sum, 5050);
  EXPECT_NE(job_id, main_id);
}

TEST(StepWorker, WaitRethrowsWhatTheJobThrewAndTheWorkerGoesOn) {
  StepWorker worker;
  worker.start([] { throw std::runtime_error("model failed"); });
  EXPECT_THROW(worker.wait(), std::runtime_error);
  std::atomic<bool> ran{false};
  worker.start([&] { ran = true; });
  worker.wait();
  EXPECT_TRUE(ran);
  worker.wait();  // idle: returns at once
}

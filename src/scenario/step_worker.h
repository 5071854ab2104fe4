#pragma once
// A second thread for the half of a simulation step that does not talk to SUMO: while the main
// thread hands positions to SUMO and steps it, the worker runs the pilots and vessel models and
// writes the outputs of the step. One persistent thread (starting a thread per step would cost
// more than the work of a small run); one job at a time.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace vw::scenario {

class StepWorker {
 public:
  StepWorker();
  ~StepWorker();
  StepWorker(const StepWorker&) = delete;
  StepWorker& operator=(const StepWorker&) = delete;

  // Starts `job` on the worker thread; the previous job must have been waited for.
  void start(std::function<void()> job);
  // Blocks until the job started last has finished; rethrows what it threw. No-op when idle.
  void wait();
  bool busy() const { return busy_; }
  // The worker thread's handle, for its scheduling (real-time runs).
  std::thread::native_handle_type native_handle() { return thread_.native_handle(); }

 private:
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::function<void()> job_;
  std::exception_ptr error_;
  bool busy_ = false;  // a job was started and not yet waited for (main thread only)
  bool pending_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace vw::scenario

#include "scenario/real_time_pacer.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace vw::scenario {
namespace {

RealTimePacer::Clock::duration seconds(double s) {
  return std::chrono::duration_cast<RealTimePacer::Clock::duration>(
      std::chrono::duration<double>(s));
}

}  // namespace

RealTimePacer::RealTimePacer(double factor, double catch_up_ratio)
    : factor_(factor), catch_up_ratio_(catch_up_ratio) {
  if (!(factor > 0.0)) throw std::invalid_argument("the real-time factor must be > 0");
  if (!(catch_up_ratio > 1.0)) throw std::invalid_argument("the catch-up ratio must be > 1");
}

void RealTimePacer::start(double sim_time_s) {
  const Clock::time_point now = Clock::now();
  start_ = now - seconds(sim_time_s / factor_);
  last_release_ = now;
  last_sim_time_s_ = sim_time_s;
  const auto utc = std::chrono::system_clock::now().time_since_epoch();
  start_utc_s_ = std::chrono::duration<double>(utc).count() - sim_time_s;
  max_lag_s_ = lag_sum_s_ = max_work_s_ = 0.0;
  steps_ = late_steps_ = 0;
}

void RealTimePacer::change_factor(double factor, double sim_time_s) {
  if (!(factor > 0.0)) throw std::invalid_argument("the real-time factor must be > 0");
  factor_ = factor;
  const Clock::time_point now = Clock::now();
  start_ = now - seconds(sim_time_s / factor_);
  last_release_ = now;
  last_sim_time_s_ = sim_time_s;
}

RealTimePacer::Clock::time_point RealTimePacer::wall_time_of(double sim_time_s) const {
  return start_ + seconds(sim_time_s / factor_);
}

double RealTimePacer::wait_for(double sim_time_s) {
  max_work_s_ =
      std::max(max_work_s_, std::chrono::duration<double>(Clock::now() - last_release_).count());
  const Clock::time_point ideal = wall_time_of(sim_time_s);
  // While late, consecutive releases keep at least 1/catch_up_ratio of their nominal spacing.
  const double nominal_gap_s = std::max(0.0, sim_time_s - last_sim_time_s_) / factor_;
  const Clock::time_point earliest = last_release_ + seconds(nominal_gap_s / catch_up_ratio_);
  const Clock::time_point deadline = std::max(ideal, earliest);
  // Sleep to just before the deadline, then spin: a sleeper is woken milliseconds late on a
  // virtual machine, and the last stretch of waiting costs at most kSpin of CPU per step.
  constexpr auto kSpin = std::chrono::milliseconds(3);
  std::this_thread::sleep_until(deadline - kSpin);
  while (Clock::now() < deadline) std::this_thread::yield();
  const Clock::time_point now = Clock::now();
  const double lag_s = std::max(0.0, std::chrono::duration<double>(now - ideal).count());
  last_release_ = now;
  last_sim_time_s_ = sim_time_s;
  ++steps_;
  lag_sum_s_ += lag_s;
  max_lag_s_ = std::max(max_lag_s_, lag_s);
  if (lag_s > 1e-3) ++late_steps_;
  return lag_s;
}

}  // namespace vw::scenario

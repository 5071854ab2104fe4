#pragma once
// Paces a simulation to the wall clock for hardware in the loop (docs/scenario.md, "Real-time
// mode"). Policy:
//  - Step k is released at its ideal deadline start + t_k / factor, with t_k the simulated time
//    of step k. Deadlines are absolute (steady_clock), never accumulated, so the run cannot drift.
//  - A late step (the previous one took too long, the host stalled) is not waited for; the pacer
//    then catches up at most catch_up_ratio times faster than real time (default 2), so the
//    system under test never sees a burst of steps, and the lag shrinks back to zero.
//  - Lag = release time − ideal deadline, measured for every step and summarised (max, mean).
#include <chrono>
#include <cstdint>

namespace vw::scenario {

class RealTimePacer {
 public:
  using Clock = std::chrono::steady_clock;

  // factor: simulated seconds per wall second (1 = real time, 2 = twice as fast), > 0.
  explicit RealTimePacer(double factor, double catch_up_ratio = 2.0);

  // Starts the clock: simulated time sim_time_s is now (the run's first step, so that SUMO's
  // start-up and the first departures do not count as lag). Also samples the system clock: the
  // UTC of simulated time 0 is then now − sim_time_s.
  void start(double sim_time_s = 0.0);
  // Blocks until simulated time t_s may be released; returns its lag in seconds (≥ 0).
  double wait_for(double sim_time_s);
  // A new factor from simulated time sim_time_s on, which is now (after a pause, too: the time
  // paused is no lag). The UTC of simulated time 0 stays as start() sampled it.
  void change_factor(double factor, double sim_time_s);

  double factor() const { return factor_; }
  // The instant simulated time sim_time_s is due (its ideal release, lag not counted).
  Clock::time_point wall_time_of(double sim_time_s) const;
  // UTC (seconds since the Unix epoch) of simulated time 0, from start().
  double start_utc_s() const { return start_utc_s_; }
  double max_lag_s() const { return max_lag_s_; }
  double mean_lag_s() const { return steps_ ? lag_sum_s_ / static_cast<double>(steps_) : 0.0; }
  std::int64_t steps() const { return steps_; }
  std::int64_t late_steps() const { return late_steps_; }  // released > 1 ms after their deadline
  // The longest work between a release and the next wait_for: when it exceeds a step's wall
  // time the simulation itself is too slow for the factor; otherwise a lag is the host's.
  double max_work_s() const { return max_work_s_; }

 private:
  double factor_;
  double catch_up_ratio_;
  Clock::time_point start_;  // wall time of simulated time 0
  Clock::time_point last_release_;
  double last_sim_time_s_ = 0.0;
  double start_utc_s_ = 0.0;
  double max_lag_s_ = 0.0;
  double lag_sum_s_ = 0.0;
  double max_work_s_ = 0.0;
  std::int64_t steps_ = 0;
  std::int64_t late_steps_ = 0;
};

}  // namespace vw::scenario

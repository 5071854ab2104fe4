#pragma once
// Many radars in real time, as a run would have them: N shore radars at different positions,
// sharing one static world and one vessel scene, each step rendering the spokes that came due
// and encoding them as CAT240 (as vwsim's radar observer does), spread over a few threads and
// paced against the wall clock. Tells whether N radars keep up and searches the largest N.
#include <cstdint>
#include <memory>
#include <vector>

#include "radar/radar_video.h"

namespace vw::bench {

struct FleetSetup {
  std::shared_ptr<const radar::StaticScene> world;
  std::vector<radar::VesselBox> vessels;  // at t = 0; they sail straight on
  double vessel_speed_mps = 5;
  radar::RadarParameters parameters;
  radar::RadarEffects effects;
  double centre_x_m = 0, centre_y_m = 0;  // sites on a square grid spiralling out from here
  double site_spacing_m = 250;
  double step_s = 1.0;  // the scenarios' step_length_s
  double simulated_s = 20;
  int threads = 2;
};

// Two verdicts: by the wall clock (what happened, other processes included: on a shared machine
// they take cores from us) and by the CPU time each thread spent on each step (whether the
// work fits when the two cores are ours).
struct FleetRun {
  int radars = 0;
  bool kept_up = false;       // wall clock: every step's video was out before the next step was due
  double max_lag_s = 0;       // latest end of a step's work after that step's wall-clock time
  double busy_fraction = 0;   // wall time spent working / simulated time
  bool fits_cpu = false;      // CPU: no thread spent more than a step's length on any step
  double max_step_cpu_s = 0;  // largest CPU time of one thread on one step
  double cpu_fraction = 0;    // CPU time of all threads / (threads × simulated time)
  std::uint64_t datagrams = 0, octets = 0;
};

class RadarFleet {
 public:
  explicit RadarFleet(FleetSetup setup);
  ~RadarFleet();
  // Runs `radars` radars for setup.simulated_s in real time (radars are created, static caches
  // built, before the clock starts, as a run builds them at start-up).
  FleetRun run(int radars);
  // The largest N that keeps up (by the wall clock, or by CPU time when `by_cpu`), by trials
  // bracketing from `first_guess` then bisecting.
  int largest_real_time(int first_guess, bool by_cpu, std::vector<FleetRun>& trials);

  struct Radar;  // one radar of the fleet and its output state

 private:
  void grow(int radars);
  FleetSetup setup_;
  std::shared_ptr<radar::VesselScene> vessel_scene_;
  std::vector<std::unique_ptr<Radar>> radars_;
};

}  // namespace vw::bench

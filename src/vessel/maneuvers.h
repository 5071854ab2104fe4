#pragma once
// The IMO standard manoeuvres (MSC.137(76), explanatory notes MSC/Circ.1053) run on the Nomoto
// model, and the figures they are judged by. Pure: no files, no printing.
//
// Every test starts on a steady straight approach at the approach speed (heading 0, north),
// rudder amidships, engines at the revolutions that hold that speed; the rudder is ordered at
// t = 10 s and moves at the type's rudder rate.
#include <optional>
#include <string>
#include <vector>

#include "vessel/vessel_type.h"
#include "world/environment.h"

namespace vw::vessel {

enum class ManeuverTest { turn, zigzag, step };

struct ManeuverSettings {
  ManeuverTest test = ManeuverTest::turn;
  double rudder_deg = 35.0;          // ordered rudder; positive to starboard
  double heading_change_deg = 10.0;  // zig-zag: heading change that reverses the rudder
  double speed_mps = 0.0;            // approach speed; ≤ 0: the type's service speed
  double duration_s = 0.0;           // ≤ 0: a default long enough for every figure
  double order_time_s = 10.0;        // when the rudder is ordered
  double step_s = 0.1;               // output and integration step
  double max_substep_s = 0.1;        // RK4 sub-step
};

struct ManeuverSample {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double psi_deg = 0.0;    // heading, [0, 360)
  double r_degps = 0.0;    // rate of turn
  double delta_deg = 0.0;  // actual rudder
  double v_mps = 0.0;      // speed through water
};

// One IMO MSC.137(76) criterion judged on the run.
struct ImoCriterion {
  std::string name;             // e.g. "tactical_diameter"
  std::optional<double> value;  // empty when the run did not reach the event
  double limit = 0.0;
  std::string unit;  // "m" or "deg"
  bool met = false;
  // The run had the conditions of the standard (35° rudder or the maximum, 10°/10°, 20°/20°,
  // 10° for the initial turning); otherwise the figure is for information.
  bool standard_conditions = false;
  std::string rule;  // the criterion in words
};

struct ManeuverResult {
  double approach_speed_mps = 0.0;
  double rudder_deg = 0.0;  // after clamping to the rudder limit
  std::vector<ManeuverSample> samples;
  // Turning circle (from the position at the rudder order, along/across the original course).
  std::optional<double> advance_m;            // along the original course at 90° heading change
  std::optional<double> transfer_m;           // across it at 90°
  std::optional<double> tactical_diameter_m;  // across it at 180°
  std::optional<double> steady_radius_m;      // circle fitted over the last full turn
  std::optional<double> steady_rot_degps;     // rate of turn at the end of the run
  std::optional<double> initial_turning_m;    // track length until 10° heading change
  // Zig-zag.
  std::optional<double> overshoot1_deg;
  std::optional<double> overshoot2_deg;
  std::vector<ImoCriterion> criteria;
  int failed_steps = 0;  // non-finite model steps (the state was held)
};

// Throws std::invalid_argument for settings out of range (the command line checks first).
ManeuverResult run_maneuver(const VesselType& type, const ManeuverSettings& settings,
                            const world::Environment& environment = world::Environment{});

// The IMO limits, for tests and documents.
double imo_first_overshoot_limit_deg(double length_over_speed_s);   // 10°/10°
double imo_second_overshoot_limit_deg(double length_over_speed_s);  // 10°/10°

const char* maneuver_test_name(ManeuverTest test);

}  // namespace vw::vessel

#pragma once
// The true kinematic state of one vessel and the orders given to it: plain data.

namespace vw::vessel {

struct VesselState {
  double x_m = 0.0;            // east, network frame
  double y_m = 0.0;            // north, network frame
  double heading_rad = 0.0;    // ψ, clockwise from north
  double speed_mps = 0.0;      // v, speed through water along the heading
  double rot_radps = 0.0;      // ω, rate of turn, positive to starboard
  double rudder_rad = 0.0;     // δ actual, positive to starboard
  double rpm_starboard = 0.0;  // actual revolutions per minute, starboard engine
  double rpm_port = 0.0;       // actual revolutions per minute, port engine
  // Velocity over ground from the last step (the sensors' SOG/COG).
  double ground_east_mps = 0.0;
  double ground_north_mps = 0.0;
};

struct VesselOrders {
  double rudder_rad = 0.0;
  double rpm_starboard = 0.0;
  double rpm_port = 0.0;
};

}  // namespace vw::vessel

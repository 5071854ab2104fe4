#pragma once
// The Nomoto vessel model of the seed paper (docs/vessel-model.md), stepped by fixed-step RK4.
#include "vessel/vessel_state.h"
#include "vessel/vessel_type.h"
#include "world/environment.h"

namespace vw::vessel {

// Time derivatives of the integrated state (v, ω, ψ, x, y) for fixed actuator values.
struct StateDerivative {
  double speed_mps2 = 0.0;
  double rot_radps2 = 0.0;
  double heading_radps = 0.0;
  double x_mps = 0.0;
  double y_mps = 0.0;
};

// Drift velocity from the environment at the vessel: w_d·current + w_w·wind.
world::FlowVector drift_velocity(const VesselType& type, const world::FlowVector& current,
                                 const world::FlowVector& wind);

StateDerivative nomoto_derivative(const VesselType& type, const VesselState& state,
                                  const world::FlowVector& drift);

// Moves the rudder and the engines towards their orders at their slew rates over dt.
void apply_actuators(const VesselType& type, const VesselOrders& orders, double dt_s,
                     VesselState& state);

// One RK4 step of length dt with the actuators and the drift held over the step.
void rk4_step(const VesselType& type, const world::FlowVector& drift, double dt_s,
              VesselState& state);

// Advances by dt_s in sub-steps of at most max_substep_s, sampling current and wind at the
// vessel at every sub-step. Returns false, leaving the state as it was, when the result is
// not finite (the caller counts a warning).
bool advance_vessel(const VesselType& type, const VesselOrders& orders,
                    const world::Environment& environment, double t_s, double dt_s,
                    double max_substep_s, VesselState& state);

}  // namespace vw::vessel

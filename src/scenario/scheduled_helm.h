#pragma once
// Take-overs and hand-backs of the scenario's events, in the step loop. A taken-over vessel is
// steered by the event's orders through its own pilot::ExternalHelm (the semantics of
// docs/traci.md: direct rudder / rpm, or autopilot heading / speed), but without a lease: it
// stays taken over until its hand_back event. An event whose vessel is not under way waits
// until the vessel departs.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pilot/external_helm.h"
#include "scenario/scenario_events.h"
#include "vessel/vessel_state.h"
#include "vessel/vessel_type.h"

namespace vw::scenario {

class ScheduledHelm {
 public:
  explicit ScheduledHelm(const std::vector<ScenarioEvent>& events);

  struct VesselAccess {
    const vessel::VesselType* type = nullptr;  // null: the vessel is not under way
    const vessel::VesselState* state = nullptr;
  };
  struct StepResult {
    std::vector<std::string> handed_back;  // their pilots must find their route again
    std::vector<std::string> messages;     // orders the vessel type rejected, for warnings
  };
  // Applies the events due by t_s (in time order, per vessel) to vessels under way.
  StepResult update(double t_s, const std::function<VesselAccess(const std::string&)>& find);

  // The helm of a vessel under a scheduled take-over, or null.
  const pilot::ExternalHelm* helm(const std::string& vessel_id) const;

  long applied() const { return applied_; }
  // Events that are due but whose vessel was not under way (not departed yet, or gone).
  long waiting(double t_s) const;
  long not_reached(double t_s) const;  // events after t_s
  // One line per event that never applied, for the run's warnings.
  std::vector<std::string> never_applied(double t_s) const;

 private:
  struct Pending {
    const ScenarioEvent* event;
    const HelmEvent* helm;
    bool done = false;
  };
  std::vector<Pending> pending_;  // time order
  std::map<std::string, pilot::ExternalHelm> helms_;
  long applied_ = 0;
};

}  // namespace vw::scenario

#pragma once
// Builds the observers a scenario asks for (sensors, AIS, radar) from its raw sections. Each
// subsystem parses and validates its own section; this is the one place that wires them in.
#include <memory>
#include <vector>

#include "scenario/scenario.h"
#include "vessel/traffic_view.h"

namespace vw::scenario {

struct ObserverContext {
  std::string out_dir;
  std::uint64_t seed = 0;
  const core::NetGeoreference* georeference = nullptr;
};

// Parses and checks the observers' sections (sensors, ais, shore_stations, radar) without
// creating anything: called before the run creates its first output.
// Throws core::ConfigError naming the scenario file and the JSON path of a bad entry.
void check_step_observer_sections(const Scenario& scenario,
                                  const core::NetGeoreference* georeference);

// Throws core::ConfigError naming the scenario file and the JSON path of a bad entry.
std::vector<std::unique_ptr<vessel::StepObserver>> build_step_observers(
    const Scenario& scenario, const ObserverContext& context);

}  // namespace vw::scenario

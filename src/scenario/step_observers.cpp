#include "scenario/step_observers.h"

#include "ais/ais_config.h"
#include "ais/ais_system.h"
#include "radar/radar_section.h"
#include "radar/radar_system.h"
#include "sensors/navigation_observer.h"
#include "sensors/sensors_section.h"

namespace vw::scenario {

void check_step_observer_sections(const Scenario& scenario,
                                  const core::NetGeoreference* georeference) {
  const SubsystemSections& s = scenario.sections;
  if (!s.ais.is_null() || !s.shore_stations.is_null())
    vw::ais::parse_ais_config(s.ais, s.shore_stations, scenario.file, scenario.base_directory);
  if (!s.sensors.is_null())
    sensors::read_sensors_section(s.sensors, scenario.file, georeference != nullptr);
  if (!s.radar.is_null())
    vw::radar::read_radar_section(s.radar, scenario.file, scenario.base_directory, georeference);
}

std::vector<std::unique_ptr<vessel::StepObserver>> build_step_observers(
    const Scenario& scenario, const ObserverContext& context) {
  std::vector<std::unique_ptr<vessel::StepObserver>> observers;
  // Each subsystem parses and validates its own section.
  if (!scenario.sections.ais.is_null() || !scenario.sections.shore_stations.is_null()) {
    vw::ais::AisSystemSetup ais{scenario.file, context.out_dir, context.seed, context.georeference};
    auto system = vw::ais::build_ais_system(scenario.sections.ais, scenario.sections.shore_stations,
                                            scenario.file, scenario.base_directory, ais);
    if (system) observers.push_back(std::move(system));
  }
  if (!scenario.sections.sensors.is_null()) {
    observers.push_back(sensors::build_navigation_sensors(
        scenario.sections.sensors, scenario.file, context.seed, context.georeference,
        context.out_dir, scheduled_sensor_failures(scenario.events), scenario.world_file));
  }
  if (!scenario.sections.radar.is_null()) {
    const vw::radar::RadarSystemSetup radar{context.out_dir,
                                            context.seed,
                                            context.georeference,
                                            {scenario.wind.east_mps, scenario.wind.north_mps}};
    observers.push_back(vw::radar::build_radar_system(scenario.sections.radar, scenario.file,
                                                      scenario.base_directory, radar));
  }
  return observers;
}

}  // namespace vw::scenario

#include "scenario/step_observers.h"

#include "ais/ais_config.h"
#include "ais/ais_system.h"
#include "direction_finder/df_system.h"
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
  std::unique_ptr<vw::ais::AisSystem> ais_system;
  if (!scenario.sections.ais.is_null() || !scenario.sections.shore_stations.is_null()) {
    vw::ais::AisSystemSetup ais{scenario.file, context.out_dir, context.seed, context.georeference};
    ais_system = vw::ais::build_ais_system(scenario.sections.ais, scenario.sections.shore_stations,
                                           scenario.file, scenario.base_directory, ais);
  }
  auto direction_finders = direction_finder::build_df_system(
      scenario.sections.direction_finders, scenario.sections.voice_calls,
      {scenario.file, context.out_dir, context.seed, scenario.world_file, context.georeference});
  if (ais_system && direction_finders) {
    // The DFs take a bearing on every AIS burst; they step after the AIS system.
    ais_system->add_burst_listener([df = direction_finders.get()](const vw::ais::BurstOnAir& b) {
      df->hear_ais_burst(b.utc_s, b.sender, b.mmsi, b.channel);
    });
  }
  if (ais_system) observers.push_back(std::move(ais_system));
  if (direction_finders) observers.push_back(std::move(direction_finders));
  if (!scenario.sections.sensors.is_null()) {
    observers.push_back(sensors::build_navigation_sensors(
        scenario.sections.sensors, scenario.file, context.seed, context.georeference,
        context.out_dir, scheduled_sensor_failures(scenario.events), scenario.world_file));
  }
  if (!scenario.sections.radar.is_null()) {
    const vw::radar::RadarSystemSetup radar{context.out_dir,
                                            context.seed,
                                            context.georeference,
                                            {scenario.wind.east_mps, scenario.wind.north_mps},
                                            scheduled_radar_outages(scenario.events)};
    observers.push_back(vw::radar::build_radar_system(scenario.sections.radar, scenario.file,
                                                      scenario.base_directory, radar));
  }
  return observers;
}

}  // namespace vw::scenario

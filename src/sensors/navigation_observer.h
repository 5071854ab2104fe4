#pragma once
// The step observer of the navigation sensors: equips each vessel when it first appears (by
// vessel id, else by vessel type), runs every sensor of every platform in a fixed order
// (vessels by id, then shore stations in file order, sensors in entry order) and hands the
// sentences to the sinks. Deterministic: the same scenario and seed give the same sentences.
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "sensors/nmea_outputs.h"
#include "sensors/ray_world.h"
#include "sensors/sensor.h"
#include "sensors/sensors_section.h"
#include "vessel/traffic_view.h"

namespace vw::sensors {

// Failures scheduled outside the sensors section (the scenario's "events"), by platform id,
// then sensor id; added to the sensors' own schedules when they are built.
struct ExtraFailures {
  using BySensor = std::map<std::string, std::vector<Failure>>;
  std::map<std::string, BySensor> vessels, vessel_types, shore_stations;
};

class NavigationSensors final : public vessel::StepObserver {
 public:
  NavigationSensors(SensorsConfig config, std::uint64_t seed, bool georeferenced,
                    const std::string& out_dir, ExtraFailures extra_failures = {});
  void on_step(const vessel::TrafficView& view) override;
  void finish() override;
  std::string name() const override { return "navigation_sensors"; }
  nlohmann::json metrics() const override;
  const NmeaOutputs& outputs() const { return *outputs_; }
  // Failures added while the run goes on (an event from the web station): added to the sensors
  // already built as the scenario's are when they are built, and to those built later.
  void add_extra_failures(const ExtraFailures& more);

 private:
  struct Equipment {
    std::vector<std::unique_ptr<Sensor>> sensors;
    std::uint64_t seen_step = 0;
    std::string type_name;  // a vessel's type (failures scheduled by vessel type)
  };
  struct Station {
    ShoreStationConfig config;
    vessel::VesselState state;  // heading_rad in the grid once the first step has given γ
    Equipment equipment;
    bool heading_in_grid = false;
  };
  Equipment build(const nlohmann::json& list, const std::string& path, const std::string& platform,
                  bool shore);
  void retire(const Equipment& e);
  static void add_failures(Equipment& e,
                           const std::map<std::string, ExtraFailures::BySensor>& by_platform,
                           const std::string& platform);

  SensorsConfig config_;
  ExtraFailures extra_failures_;
  std::uint64_t seed_;
  bool georeferenced_;
  std::unique_ptr<NmeaOutputs> outputs_;
  std::unique_ptr<RayWorld> rays_;  // only when some sensor ranges
  bool need_rays_ = false;
  std::unordered_map<std::string, Equipment> vessels_;
  // Last step's vessels in view order (id, equipment in vessels_): the view keeps its order
  // from step to step, so vessel i is found without hashing its id; a miss asks the map.
  std::vector<std::pair<const std::string*, Equipment*>> by_view_index_;
  std::vector<Station> stations_;
  std::unordered_map<std::string, int> source_counter_;  // per talker: IEC 61162-450 SFI numbers
  std::uint64_t step_ = 0;
  std::uint64_t platforms_equipped_ = 0;
  std::map<std::string, std::uint64_t> sentences_by_type_;  // of retired sensors + at finish
};

// The one call step_observers.cpp makes: null section → no observer. `chart_world_file`: the
// scenario's world file ("": none), whose MAGVAR features give the magnetic variation when the
// section has no "magnetic_variation".
std::unique_ptr<vessel::StepObserver> build_navigation_sensors(
    const nlohmann::json& section, const std::string& scenario_file, std::uint64_t seed,
    const core::NetGeoreference* georeference, const std::string& out_dir,
    ExtraFailures extra_failures = {}, const std::string& chart_world_file = "");

}  // namespace vw::sensors

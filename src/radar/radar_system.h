#pragma once
// The radar subsystem of a run: shore radar sites and radars carried by vessels, sharing one
// static world scene and one vessel scene (updated once per step). Each radar turns at its own
// rate, renders the spokes its antenna swept since the last step and sends them as ASTERIX
// CAT240 over UDP and into a pcap, and pictures chosen revolutions as PPI PNGs.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/geodesy.h"
#include "radar/radar_outage.h"
#include "radar/radar_scene.h"
#include "radar/radar_section.h"
#include "vessel/traffic_view.h"
#include "world/environment.h"

namespace vw::radar {

struct RadarSystemSetup {
  std::string out_dir = ".";
  std::uint64_t seed = 1;
  const core::NetGeoreference* georeference = nullptr;
  world::FlowVector wind;  // sea state and clutter direction when the section gives none
  RadarOutages outages;    // the scenario's radar_failure events
};

// Box model of a vessel type at a state (hull to the freeboard, superstructure to the air draft).
VesselBox vessel_box(const vessel::VesselType& type, const vessel::VesselState& state);

class RadarSystem final : public vessel::StepObserver {
 public:
  // Throws core::ConfigError (bad values, a site on land below the terrain, an unreachable
  // UDP destination) naming the scenario file and the JSON path.
  RadarSystem(RadarSectionConfig config, const RadarSystemSetup& setup);
  // Same, sharing an already built static scene (tests, benchmarks).
  RadarSystem(RadarSectionConfig config, const RadarSystemSetup& setup,
              std::shared_ptr<const StaticScene> world);
  ~RadarSystem() override;
  void on_step(const vessel::TrafficView& view) override;
  void finish() override;
  std::string name() const override { return "radar"; }
  nlohmann::json metrics() const override;
  // Failures added while the run goes on (an event from the web station): the same schedule as
  // the scenario's, in force from the next step.
  void add_outages(const RadarOutages& outages);

 private:
  struct Unit;
  void add_unit(const RadarSiteConfig& c, bool on_vessel, const std::string& vessel_id);
  void follow_weather(const vessel::TrafficView& view);
  bool out_of_order(const Unit& u, double t_s) const;
  std::size_t weather_changes_ = 0;  // weather events in force so far
  RadarSectionConfig config_;
  RadarSystemSetup setup_;
  std::shared_ptr<const StaticScene> world_;
  std::shared_ptr<VesselScene> vessels_;
  std::vector<std::unique_ptr<Unit>> units_;
};

std::unique_ptr<vessel::StepObserver> build_radar_system(const nlohmann::json& section,
                                                         const std::string& file,
                                                         const std::string& base_directory,
                                                         const RadarSystemSetup& setup);

}  // namespace vw::radar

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
#include "radar/radar_plot.h"
#include "radar/radar_scene.h"
#include "radar/radar_section.h"
#include "radar/radar_tracker.h"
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

// Hears what each radar produces, as it produces it, for a live picture (the web station's PPI
// overlay). Called from on_step, on the thread that steps the observers.
class RadarListener {
 public:
  virtual ~RadarListener() = default;
  // `count` spokes from spoke number `first_spoke` (counted from the radar's start; spoke
  // s mod azimuths of a revolution, 0 at true north, clockwise), cells row by row: the cells
  // CAT240 carries. The antenna is at (x, y) in the net frame.
  virtual void spokes(const std::string& radar_id, const RadarParameters& p, double t_s,
                      double antenna_x_m, double antenna_y_m, std::uint64_t first_spoke,
                      std::uint32_t count, const std::uint8_t* cells) = 0;
  // With processing, at the end of each step: the step's plots and the tracker's tracks.
  virtual void processed(const std::string& radar_id, const RadarParameters& p, double t_s,
                         double antenna_x_m, double antenna_y_m, double true_north_grid_rad,
                         const std::vector<RadarPlot>& plots,
                         const std::vector<RadarTrack>& tracks) = 0;
};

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
  // One listener at most (null: none).
  void set_listener(std::shared_ptr<RadarListener> listener) { listener_ = std::move(listener); }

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
  std::shared_ptr<RadarListener> listener_;
};

std::unique_ptr<vessel::StepObserver> build_radar_system(const nlohmann::json& section,
                                                         const std::string& file,
                                                         const std::string& base_directory,
                                                         const RadarSystemSetup& setup);

}  // namespace vw::radar

#pragma once
// The processing chain of one radar (docs/radar-processing.md): plots from its video (`video`)
// or from the truth (`model`), a tracker on them, and the outputs: ASTERIX CAT010 plot and
// track reports over UDP and into a pcap, a CSV of the tracks, and for ship radars NMEA TTM and
// TLL (ARPA targets) into a log. RadarSystem feeds it spoke blocks or swept sectors during a
// step and calls end_step once the step's spokes are done.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "radar/plot_model.h"
#include "radar/radar_parameters.h"
#include "radar/radar_plot.h"
#include "radar/radar_processing_config.h"
#include "radar/radar_scene.h"
#include "radar/radar_tracker.h"

namespace vw::radar {

struct RadarProcessorSetup {
  std::string scenario_file, json_path;  // error messages
  std::string radar_id;
  std::string out_dir = ".";
  std::string file_suffix;  // ship radars: ".VESSEL" before each output file's extension
  const core::NetGeoreference* georeference = nullptr;
  std::uint64_t seed = 1;
  std::uint16_t index = 0;  // radar index: default source port 41000 + index
  std::uint8_t sac = 0, sic = 1;
  bool ship_radar = false;
  double sea_state = 2;
  std::vector<RainCell> rain;  // the weather's rain cells (model mode)
  double start_t_s = 0;
};

class RadarProcessor {
 public:
  // Throws core::ConfigError naming the scenario file and JSON path when an output cannot be
  // opened.
  RadarProcessor(const ProcessingConfig& config, const RadarParameters& p,
                 std::shared_ptr<const StaticScene> world, const RadarProcessorSetup& setup);
  ~RadarProcessor();
  ProcessingMode mode() const;
  // The radar began turning at t_s (spoke 0 of revolution 0); before any spokes.
  void start(double t_s);
  void set_antenna(double x_m, double y_m, double true_north_grid_rad, int own_vessel,
                   double own_east_mps, double own_north_mps);
  // A new sea state and rain cells (weather events): the model's clutter follows them.
  void set_weather(double sea_state, const std::vector<RainCell>& rain);
  // video: `count` spokes starting at spoke number `first_spoke` (from the start), cells
  // row by row.
  void add_spokes(std::uint64_t first_spoke, std::uint32_t count, const std::uint8_t* cells);
  // model: the sector [first_spoke, first_spoke + count) was swept; targets at `t_s`.
  void sweep(std::uint64_t first_spoke, std::uint64_t count,
             const std::vector<ModelTarget>& targets, double t_s);
  // The step at `t_s` (UTC `utc_s`) is done: track the step's plots and send what came of it.
  void end_step(double t_s, double utc_s);
  void finish();
  nlohmann::json metrics() const;
  // After end_step: that step's plots, and the tracks (tentative and confirmed) as they stand.
  const std::vector<RadarPlot>& step_plots() const;
  const std::vector<RadarTrack>& tracks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vw::radar

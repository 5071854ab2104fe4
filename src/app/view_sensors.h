#pragma once
// What `vwsim view` replays of a finished run's sensors (docs/web-station.md, "View a finished
// run"): the AIS logs (every tag-block AIS log in the folder, one per receiver), the CAT240
// pcaps (every radar video pcap in the folder, indexed once) and the radars' tracks (the
// tracks CSV, else the CAT010 pcap, that the scenario's radar section names), placed with the
// scenario's stations and sites. Warnings (a file cut short, a radar without a place) go to
// stderr; a malformed AIS log is an error naming the file and line.
#include <filesystem>
#include <memory>

#include "scenario/scenario.h"
#include "web/run_replay.h"
#include "web/sensor_replay.h"

namespace vw::app {

// Null when the run left no AIS log and no radar file.
std::shared_ptr<web::SensorReplay> sensor_replay_of(const std::filesystem::path& run_dir,
                                                    const scenario::Scenario& scenario,
                                                    const web::RunReplay& truth,
                                                    double start_utc_s);

}  // namespace vw::app

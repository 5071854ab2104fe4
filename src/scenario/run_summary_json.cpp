#include "scenario/run_summary_json.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/output_file.h"

namespace vw::scenario {
namespace {

// Mean and maximum of one per-trip figure, for summary.json.
nlohmann::ordered_json trip_statistics(const std::vector<Trip>& trips, double Trip::*field) {
  double sum = 0.0, max = 0.0;
  for (const auto& t : trips) {
    sum += t.*field;
    max = std::max(max, t.*field);
  }
  nlohmann::ordered_json j;
  j["count"] = trips.size();
  j["mean"] = trips.empty() ? 0.0 : sum / static_cast<double>(trips.size());
  j["max"] = max;
  return j;
}

}  // namespace

void reserve_summary_json(const std::string& path) {
  const std::string partial = path + ".partial";
  std::error_code ec;
  std::filesystem::remove(path, ec);  // an earlier run's summary would speak for this one
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw io::OutputError(partial + ": cannot create the run's summary: " + std::strerror(errno));
  }
  // Blocks of the file system, not a hole: a disk that fills up later cannot take them.
  const int error_number = ::posix_fallocate(fd, 0, kSummaryReserveBytes);
  ::close(fd);
  if (error_number != 0 && error_number != EOPNOTSUPP && error_number != EINVAL) {
    throw io::OutputError(
        partial + ": cannot reserve room for the run's summary: " + std::strerror(error_number));
  }
}

void write_summary_json(const std::string& path, const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["complete"] = s.complete;
  if (!s.error.empty()) j["error"] = s.error;
  j["seed"] = s.seed;
  j["steps"] = s.steps;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = s.wall_time_s;
  j["vessels_departed"] = s.departed;
  j["vessels_refused"] = s.refused;
  j["vessels_arrived"] = s.arrived;
  j["vessels_under_way_at_end"] = s.under_way_at_end;
  j["vessels_under_way_max"] = s.max_under_way;
  j["truth_rows"] = s.truth_rows;
  j["vessels_moored_at_end"] = s.moored_at_end;
  j["groundings"] = s.groundings;
  j["grounding_chart"] = s.grounding_chart;
  j["grounding_events"] = s.grounding_events;
  j["near_misses"] = s.near_misses;
  j["collisions"] = s.collisions;
  if (s.min_hull_clearance_m < 1e299) j["min_hull_clearance_m"] = s.min_hull_clearance_m;
  j["encounters"] = s.encounters;
  j["behaviours"] = s.behaviours.is_null() ? nlohmann::json::object() : s.behaviours;
  j["structures"] = s.structures.is_null() ? nlohmann::json::array() : s.structures;
  j["warnings"] = s.warnings;
  j["warning_messages"] = s.warning_messages;
  j["travel_time_s"] = trip_statistics(s.trips, &Trip::travel_s);
  j["waiting_time_s"] = trip_statistics(s.trips, &Trip::waiting_s);
  j["trips"] = nlohmann::json::array();
  for (const auto& t : s.trips) {
    j["trips"].push_back({{"id", t.id},
                          {"type", t.type},
                          {"depart_s", t.depart_s},
                          {"travel_s", t.travel_s},
                          {"waiting_s", t.waiting_s},
                          {"dwell_s", t.dwell_s}});
  }
  if (s.real_time.factor > 0.0) {
    j["real_time"] = {{"factor", s.real_time.factor},
                      {"start_utc_s", s.real_time.start_utc_s},
                      {"max_lag_s", s.real_time.max_lag_s},
                      {"mean_lag_s", s.real_time.mean_lag_s},
                      {"late_steps", s.real_time.late_steps},
                      {"max_step_work_s", s.real_time.max_step_work_s},
                      {"host", s.real_time.host}};
  }
  j["events"] = {{"applied", s.events.applied},
                 {"waiting", s.events.waiting},
                 {"not_reached", s.events.not_reached}};
  if (!s.events.added.empty()) j["events"]["added"] = s.events.added;
  if (!s.web.is_null()) j["web"] = s.web;
  if (!s.vessels_added.empty()) j["vessels_added"] = s.vessels_added;
  j["observers"] = s.observer_metrics.is_null() ? nlohmann::json::object() : s.observer_metrics;
  const double n = static_cast<double>(std::max<long>(1, s.timing.vessel_steps));
  j["timing"] = {{"vessel_steps", s.timing.vessel_steps},
                 {"sumo_step_us_per_vessel_step", 1e6 * s.timing.sumo_step_s / n},
                 {"pilot_and_model_us_per_vessel_step", 1e6 * s.timing.vessels_s / n},
                 {"traffic_us_per_vessel_step", 1e6 * s.timing.traffic_s / n},
                 {"move_us_per_vessel_step", 1e6 * s.timing.move_s / n},
                 {"output_us_per_vessel_step", 1e6 * s.timing.output_s / n},
                 {"traci_us_per_vessel_step", 1e6 * s.timing.traci_s / n},
                 {"loop_wall_us_per_vessel_step", 1e6 * s.timing.loop_s / n},
                 {"hand_overs_per_vessel_step", static_cast<double>(s.timing.hand_overs) / n},
                 {"sumo_steps", s.timing.sumo_steps}};
  j["traci"] = {{"take_overs", s.traci.take_overs},
                {"hand_backs", s.traci.hand_backs},
                {"timeouts", s.traci.timeouts},
                {"orders_applied", s.traci.orders_applied},
                {"orders_rejected", s.traci.orders_rejected},
                {"clients_lost", s.traci.clients_lost},
                {"connections_refused", s.traci.connections_refused},
                {"clients_timed_out", s.traci.clients_timed_out},
                {"commands_refused", s.traci.commands_refused}};
  // The run's record, written whatever happened to the run (its "complete" says whether the
  // outputs are), into the room reserve_summary_json kept for it: a full disk still gets it.
  const std::string text = j.dump(2) + "\n";
  const std::string partial = path + ".partial";
  std::FILE* f = std::fopen(partial.c_str(), "r+b");
  if (!f) f = std::fopen(partial.c_str(), "wb");
  const bool written = f && std::fwrite(text.data(), 1, text.size(), f) == text.size() &&
                       std::fflush(f) == 0 &&
                       ::ftruncate(::fileno(f), static_cast<off_t>(text.size())) == 0;
  const int error_number = errno;
  if (f) std::fclose(f);
  std::error_code ec;
  if (!written) {
    std::fprintf(stderr, "vwsim: %s: cannot write the run's summary: %s\n", partial.c_str(),
                 std::strerror(error_number));
  } else if (std::filesystem::rename(partial, path, ec); ec) {
    std::fprintf(stderr, "vwsim: %s: cannot rename: %s\n", partial.c_str(), ec.message().c_str());
  }
}

}  // namespace vw::scenario

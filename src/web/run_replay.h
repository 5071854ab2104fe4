#pragma once
// The picture of a finished run at any time, for `vwsim view RUN_DIR` (docs/web-station.md,
// "View a finished run"): truth.csv read once, each logged time a picture of the same shape as
// the live run's, so the page and GET /api/state?t_s= are shared with `vwsim run --web`.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vessel/vessel_type.h"
#include "web/live_picture.h"

namespace vw::web {

using VesselTypeLookup =
    std::function<std::shared_ptr<const vessel::VesselType>(const std::string& name)>;

class RunReplay {
 public:
  // Reads a georeferenced truth.csv (lat_deg, lon_deg columns). `type_of` gives each type's
  // size (null: a type of that name without a size). Throws std::runtime_error naming the file
  // and the line when the file cannot be read or is not vwsim's truth log.
  RunReplay(const std::string& truth_csv, const VesselTypeLookup& type_of, double start_utc_s);

  // The vessels at the latest logged time at or before t_s (the first logged time before it).
  LivePicture at(double t_s) const;
  const std::vector<double>& times_s() const { return times_s_; }
  std::size_t rows() const { return rows_; }
  // Every vessel of the log once, in the order they first appear (as the run met them).
  const std::vector<LiveVessel>& first_appearances() const { return first_appearances_; }
  // Where a vessel was at the latest logged time at or before t_s; nullopt when not under way.
  std::optional<LiveVessel> vessel_at(const std::string& vessel_id, double t_s) const;

 private:
  std::vector<double> times_s_;
  std::vector<std::vector<LiveVessel>> pictures_;
  std::vector<LiveVessel> first_appearances_;
  double start_utc_s_ = 0.0;
  std::size_t rows_ = 0;
};

}  // namespace vw::web

#pragma once
// The bearing a VHF direction finder measures to a transmitting vessel (docs/direction-finder.md):
// the true great-circle bearing from the station, plus a fixed bias, plus Gaussian noise of σ,
// plus multipath: when the transmitter is closer to land than `multipath_land_m`, reflections
// off the shore add a further Gaussian error whose σ grows linearly from 0 at that distance to
// `multipath_sigma_deg` at the waterline. Beyond `max_range_m` nothing is measured.
#include <optional>

#include "core/geodesy.h"
#include "core/random_stream.h"

namespace vw::direction_finder {

struct DfErrorModel {
  double sigma_deg = 2.0;  // typical of VTS VHF DF (class A installations: 1–2° rms)
  double bias_deg = 0.0;   // alignment error of the antenna
  double multipath_land_m = 500.0;
  double multipath_sigma_deg = 5.0;
  double max_range_m = 60000.0;
};

struct DfBearing {
  double true_bearing_deg = 0.0;      // what a perfect DF would give
  double measured_bearing_deg = 0.0;  // [0, 360)
  double sigma_deg = 0.0;             // σ of this measurement (noise and multipath combined)
  double range_m = 0.0;
};

// Initial great-circle bearing from `from` to `to`, degrees clockwise from true north, [0, 360).
double true_bearing_deg(core::GeoPoint from, core::GeoPoint to);
// Great-circle distance on the mean-radius sphere.
double great_circle_m(core::GeoPoint from, core::GeoPoint to);

// One measurement; distance_to_land_m < 0 means unknown (no multipath term). Draws from `rng`
// only when the transmitter is in range, so streams stay aligned with what was measured.
std::optional<DfBearing> measure_bearing(core::GeoPoint station, core::GeoPoint transmitter,
                                         double distance_to_land_m, const DfErrorModel& model,
                                         core::RandomStream& rng);

}  // namespace vw::direction_finder

#include "sensors/depth_sounder.h"

#include <cmath>
#include <limits>

#include "protocols/nmea0183.h"
#include "sensors/depth_lookup.h"

namespace vw::sensors {
namespace nmea = protocols::nmea;

const std::vector<std::string>& DepthSounder::channel_names() {
  static const std::vector<std::string> c{"depth_m"};
  return c;
}

double DepthSounder::transducer_depth_m(const vessel::VesselType& t) const {
  return p_.transducer_depth_m >= 0.0 ? p_.transducer_depth_m : t.draft_m;
}

void DepthSounder::truth_values(const Truth& t, const SensorWorld& w, double* v) {
  v[0] = std::numeric_limits<double>::quiet_NaN();
  if (!w.depth || !t.type) return;
  const auto chart = w.depth->depth_m(mount_point(t.state, p_.transducer_forward_m, 0.0));
  if (!chart) return;
  const double below = *chart - transducer_depth_m(*t.type);
  if (below > 0.0 && below <= p_.max_range_m) v[0] = below;
}

void DepthSounder::encode(const Truth& t, const SensorWorld&, const double* m, bool valid,
                          SampleSentences& out) {
  std::optional<double> d;
  if (valid && std::isfinite(m[0])) d = std::max(0.0, m[0]);
  const double offset = t.type ? transducer_depth_m(*t.type) - t.type->draft_m : 0.0;
  for (const auto& f : common().sentences) {
    if (f == "DBT")
      out.emit(nmea::encode_dbt({d}, out.buffer, common().talker));
    else if (f == "DPT")
      out.emit(nmea::encode_dpt({d, offset, p_.max_range_m}, out.buffer, common().talker));
  }
}

std::unique_ptr<Sensor> build_depth_sounder(core::ObjectReader& r, const SensorBuild& b) {
  if (b.shore) r.fail(r.at("type"), "a depth sounder belongs on a vessel");
  DepthSounderParameters p;
  p.transducer_forward_m = mount_offset_m(r, "transducer_forward_m");
  if (r.optional("transducer_depth_m"))
    p.transducer_depth_m = r.non_negative("transducer_depth_m", 0.0);
  p.max_range_m = r.number("max_range_m", p.max_range_m);
  if (!(p.max_range_m > 0.0)) r.fail(r.at("max_range_m"), "must be > 0 m");
  const auto& ch = DepthSounder::channel_names();
  SensorCommon c = b.read_common(r, {1.0, "SD", {"DBT", "DPT"}, {"DBT", "DPT"}}, ch);
  ChannelErrorConfig e;  // 0.1 m white, sound-speed scale error 0 unless configured
  e.noise_sigma = 0.1;
  auto errors = b.read_errors(r, ch, {e});
  return std::make_unique<DepthSounder>(std::move(c), std::move(errors), b.rng(), p);
}

}  // namespace vw::sensors

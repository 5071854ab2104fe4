#include "sensors/distance_meter.h"

#include <cmath>
#include <limits>

#include "core/angles.h"
#include "protocols/nmea0183.h"
#include "sensors/ray_world.h"

namespace vw::sensors {
namespace nmea = protocols::nmea;

const std::vector<std::string>& DistanceMeter::channel_names() {
  static const std::vector<std::string> c{"range_m"};
  return c;
}

void DistanceMeter::truth_values(const Truth& t, const SensorWorld& w, double* v) {
  v[0] = std::numeric_limits<double>::quiet_NaN();
  if (!w.rays) return;
  const core::NetPoint o = mount_point(t.state, p_.forward_m, p_.starboard_m);
  const double centre = t.state.heading_rad + core::deg_to_rad(p_.bearing_deg);
  const int rays = p_.kind == DistanceKind::kUltrasonic && p_.beam_width_deg > 0.0 ? 5 : 1;
  std::optional<double> best;
  for (int k = 0; k < rays; ++k) {
    const double off = rays == 1 ? 0.0 : (k / 4.0 - 0.5) * core::deg_to_rad(p_.beam_width_deg);
    const auto hit = w.rays->cast(o, centre + off, p_.max_range_m, t.platform_id);
    if (hit && *hit >= p_.min_range_m && (!best || *hit < *best)) best = hit;
  }
  if (best) v[0] = *best;
}

void DistanceMeter::encode(const Truth&, const SensorWorld&, const double* m, bool valid,
                           SampleSentences& out) {
  const bool echo = valid && std::isfinite(m[0]);
  nmea::SentenceWriter w(out.buffer, "P", "VWWDST");
  w.text(name_field_)
      .character(p_.kind == DistanceKind::kLaser ? 'L' : 'U')
      .fixed(core::wrap_360(p_.bearing_deg), 1);
  if (echo)
    w.fixed(std::max(0.0, m[0]), 2);
  else
    w.empty();
  out.emit(w.status(echo).finish());
}

std::unique_ptr<Sensor> build_distance_meter(core::ObjectReader& r, const SensorBuild& b,
                                             DistanceKind kind) {
  DistanceParameters p;
  p.kind = kind;
  if (kind == DistanceKind::kLaser) {
    p.max_range_m = 150.0;
    p.min_range_m = 0.5;
    p.beam_width_deg = 0.0;
  }
  p.forward_m = mount_offset_m(r, "forward_m");
  p.starboard_m = mount_offset_m(r, "starboard_m");
  p.bearing_deg =
      r.in_range("bearing_deg", p.bearing_deg, -360.0, 360.0, "degrees from the bow, clockwise");
  p.max_range_m = r.number("max_range_m", p.max_range_m);
  if (!(p.max_range_m > 0.0 && p.max_range_m <= 5000.0))
    r.fail(r.at("max_range_m"), "must be > 0 and ≤ 5000 m");
  p.min_range_m = r.non_negative("min_range_m", p.min_range_m);
  if (p.min_range_m >= p.max_range_m) r.fail(r.at("min_range_m"), "must be below max_range_m");
  if (kind == DistanceKind::kUltrasonic) {
    p.beam_width_deg = r.non_negative("beam_width_deg", p.beam_width_deg);
    if (p.beam_width_deg > 120.0) r.fail(r.at("beam_width_deg"), "must be ≤ 120°");
  }
  const auto& ch = DistanceMeter::channel_names();
  SensorCommon c =
      b.read_common(r, {kind == DistanceKind::kLaser ? 10.0 : 5.0, "P", {"DST"}, {"DST"}}, ch);
  if (!r.value().contains("id"))
    r.fail(r.at("id"), "is missing",
           "distance meters need an \"id\" (it is written in every sentence)");
  if (c.name.size() > 16) r.fail(r.at("id"), "must be at most 16 characters (the sentence has 82)");
  ChannelErrorConfig e;
  e.noise_sigma = kind == DistanceKind::kLaser ? 0.02 : 0.05;
  auto errors = b.read_errors(r, ch, {e});
  return std::make_unique<DistanceMeter>(std::move(c), std::move(errors), b.rng(), p);
}

}  // namespace vw::sensors

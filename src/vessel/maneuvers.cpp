#include "vessel/maneuvers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/angles.h"
#include "vessel/nomoto_model.h"

namespace vw::vessel {
namespace {

using core::deg_to_rad;
using core::rad_to_deg;

bool near(double a, double b) { return std::abs(a - b) < 1e-6; }

// Least-squares circle through points (Kåsa): centre and radius, in centred coordinates for
// conditioning. Exact for points on a circle.
std::optional<double> fitted_radius(const std::vector<ManeuverSample>& s, std::size_t from) {
  const std::size_t n = s.size() - from;
  if (n < 10) return std::nullopt;
  double mx = 0, my = 0;
  for (std::size_t i = from; i < s.size(); ++i) mx += s[i].x_m, my += s[i].y_m;
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  // Normal equations of  x² + y² = 2a·x + 2b·y + c  in centred coordinates.
  double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, sz = 0;
  for (std::size_t i = from; i < s.size(); ++i) {
    const double x = s[i].x_m - mx, y = s[i].y_m - my, z = x * x + y * y;
    sxx += x * x, sxy += x * y, syy += y * y, sxz += x * z, syz += y * z, sz += z;
  }
  const double det = sxx * syy - sxy * sxy;
  if (!(std::abs(det) > 0.0)) return std::nullopt;
  const double a = 0.5 * (sxz * syy - syz * sxy) / det;
  const double b = 0.5 * (syz * sxx - sxz * sxy) / det;
  const double c = sz / static_cast<double>(n);  // mean of x, y is 0 in centred coordinates
  return std::sqrt(a * a + b * b + c);
}

// Interpolated value of a sample quantity where the heading change crosses `level`.
struct Crossing {
  std::size_t index = 0;  // first sample at or past the level
  double fraction = 0.0;  // of the way from index − 1 to index
};

std::optional<Crossing> first_crossing(const std::vector<double>& change, double level,
                                       std::size_t from) {
  for (std::size_t i = std::max<std::size_t>(from, 1); i < change.size(); ++i) {
    if (change[i - 1] < level && change[i] >= level) {
      return Crossing{i, (level - change[i - 1]) / (change[i] - change[i - 1])};
    }
  }
  return std::nullopt;
}

double lerp(double a, double b, double f) { return a + f * (b - a); }

ImoCriterion criterion(std::string name, std::optional<double> value, double limit,
                       std::string unit, bool standard, std::string rule) {
  ImoCriterion c;
  c.name = std::move(name);
  c.value = value;
  c.limit = limit;
  c.unit = std::move(unit);
  c.met = value.has_value() && *value <= limit + 1e-9;
  c.standard_conditions = standard;
  c.rule = std::move(rule);
  return c;
}

}  // namespace

double imo_first_overshoot_limit_deg(double l_over_v_s) {
  if (l_over_v_s < 10.0) return 10.0;
  if (l_over_v_s >= 30.0) return 20.0;
  return 5.0 + 0.5 * l_over_v_s;
}

double imo_second_overshoot_limit_deg(double l_over_v_s) {
  if (l_over_v_s < 10.0) return 25.0;
  if (l_over_v_s >= 30.0) return 40.0;
  return 17.5 + 0.75 * l_over_v_s;
}

const char* maneuver_test_name(ManeuverTest test) {
  switch (test) {
    case ManeuverTest::turn: return "turn";
    case ManeuverTest::zigzag: return "zigzag";
    case ManeuverTest::step: return "step";
  }
  return "?";
}

ManeuverResult run_maneuver(const VesselType& type, const ManeuverSettings& settings,
                            const world::Environment& environment) {
  if (!(settings.step_s > 0.0) || !(settings.max_substep_s > 0.0) || settings.order_time_s < 0.0) {
    throw std::invalid_argument("maneuver: step, sub-step must be > 0 and the order time >= 0");
  }
  if (settings.test == ManeuverTest::zigzag &&
      (!(settings.heading_change_deg > 0.0) || settings.rudder_deg == 0.0)) {
    throw std::invalid_argument("zig-zag needs a rudder angle != 0 and a heading change > 0");
  }
  ManeuverResult result;
  const double u = settings.speed_mps > 0.0 ? settings.speed_mps : type.service_speed_mps;
  result.approach_speed_mps = u;
  const double max_deg = rad_to_deg(type.rudder_max_rad);
  const double rudder_deg = std::clamp(settings.rudder_deg, -max_deg, max_deg);
  result.rudder_deg = rudder_deg;
  const double side = rudder_deg < 0.0 ? -1.0 : 1.0;  // the turn's sense: starboard +1
  const double delta = deg_to_rad(std::abs(rudder_deg));
  const double t_yaw = type.yaw_time_constant_s_by_speed(u);

  // Steady straight approach: speed held by the engines, rudder amidships.
  VesselState s;
  s.speed_mps = u;
  s.rpm_starboard = s.rpm_port = type.steady_speed_mps_by_rpm.inverse(u);
  VesselOrders orders{0.0, s.rpm_starboard, s.rpm_port};

  const bool fixed_duration = settings.duration_s > 0.0;
  const double t_cap = fixed_duration ? settings.duration_s : settings.order_time_s + 7200.0;
  const double dt = settings.step_s;

  std::vector<double> change;  // heading change since the start, deg, positive in the turn's sense
  auto sample = [&](double t) {
    result.samples.push_back({std::round(t * 1e6) / 1e6, s.x_m, s.y_m, core::wrap_360(rad_to_deg(s.heading_rad)),
                              rad_to_deg(s.rot_radps), rad_to_deg(s.rudder_rad), s.speed_mps});
  };
  sample(0.0);
  change.push_back(0.0);

  // Zig-zag state: which way the rudder is ordered (in the turn's sense), reversals so far, and
  // the extreme heading change since the last reversal.
  double zz_side = 1.0;
  int reversals = 0;
  double extreme = 0.0;
  bool extreme_passed = false;
  std::optional<double> settled_change;  // heading change when the transient had died

  const auto n_steps = static_cast<long>(std::ceil(t_cap / dt - 1e-9));
  for (long k = 0; k < n_steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t + 1e-9 >= settings.order_time_s) {
      orders.rudder_rad = side * (settings.test == ManeuverTest::zigzag ? zz_side : 1.0) * delta;
    }
    // Zig-zag: the heading reaches ±h within this step: integrate to that instant, reverse the
    // rudder there (a discrete check at step ends would execute late by up to one step).
    double dt_first = dt;
    if (settings.test == ManeuverTest::zigzag && t + 1e-9 >= settings.order_time_s) {
      const double e_now = change.back();
      const double rate = side * rad_to_deg(s.rot_radps);
      const double target = zz_side * settings.heading_change_deg;
      if ((zz_side > 0.0 ? e_now < target : e_now > target) && rate * zz_side > 0.0 &&
          (zz_side > 0.0 ? e_now + rate * dt >= target : e_now + rate * dt <= target)) {
        dt_first = std::clamp((target - e_now) / rate, 0.0, dt);
      }
    }
    if (!advance_vessel(type, orders, environment, t, dt_first, settings.max_substep_s, s)) {
      ++result.failed_steps;
    }
    if (dt_first < dt) {
      zz_side = -zz_side;
      ++reversals;
      extreme = settings.heading_change_deg;
      extreme_passed = false;
      orders.rudder_rad = side * zz_side * delta;
      if (!advance_vessel(type, orders, environment, t + dt_first, dt - dt_first,
                          settings.max_substep_s, s)) {
        ++result.failed_steps;
      }
    }
    const double t_next = static_cast<double>(k + 1) * dt;
    const double previous_psi = deg_to_rad(result.samples.back().psi_deg);
    change.push_back(change.back() +
                     side * rad_to_deg(core::wrap_pi(s.heading_rad - previous_psi)));
    sample(t_next);
    const double e = change.back();

    if (settings.test == ManeuverTest::zigzag && t_next > settings.order_time_s) {
      const double h = settings.heading_change_deg;
      // The overshoot after a reversal: how far the heading went past ±h before turning back.
      if (reversals > 0 && !extreme_passed) {
        const double beyond = zz_side < 0.0 ? e : -e;  // heading still going the old way
        if (beyond > extreme) {
          extreme = beyond;
        } else {
          extreme_passed = true;
          if (reversals == 1) result.overshoot1_deg = extreme - h;
          if (reversals == 2) result.overshoot2_deg = extreme - h;
        }
      }
      // Reached ±h exactly at a step end (the split above handles crossings within a step).
      if ((zz_side > 0.0 && e >= h) || (zz_side < 0.0 && e <= -h)) {
        zz_side = -zz_side;
        ++reversals;
        extreme = zz_side < 0.0 ? e : -e;
        extreme_passed = false;
      }
      if (!fixed_duration && reversals == 4) break;  // the 5th execute: both overshoots known
    }
    // Default end: the yaw transient has died (8 T, e^-8 = 3e-4) and, for the turn, a full
    // circle was sailed after that, so the fitted steady circle is free of the transient.
    if (!fixed_duration && settings.test != ManeuverTest::zigzag && t_next > settings.order_time_s) {
      const bool settled = t_next >= settings.order_time_s + 8.0 * t_yaw;
      if (settled && !settled_change) settled_change = e;
      const bool turned = settings.test == ManeuverTest::step ||
                          (settled_change && e >= 720.0 && e - *settled_change >= 370.0);
      if (settled && turned) break;
    }
  }

  // Figures relative to the position and course at the rudder order.
  const auto order_index = static_cast<std::size_t>(std::lround(settings.order_time_s / dt));
  const std::size_t i0 = std::min(order_index, result.samples.size() - 1);
  const double x0 = result.samples[i0].x_m, y0 = result.samples[i0].y_m;
  auto along = [&](std::size_t i) { return result.samples[i].y_m - y0; };
  auto across = [&](std::size_t i) { return side * (result.samples[i].x_m - x0); };
  auto at_crossing = [&](const Crossing& c, auto&& f) { return lerp(f(c.index - 1), f(c.index), c.fraction); };

  if (const auto c10 = first_crossing(change, 10.0, i0)) {
    double track = 0.0;
    for (std::size_t i = i0 + 1; i < c10->index; ++i) {
      track += std::hypot(result.samples[i].x_m - result.samples[i - 1].x_m,
                          result.samples[i].y_m - result.samples[i - 1].y_m);
    }
    const auto& a = result.samples[c10->index - 1];
    const auto& b = result.samples[c10->index];
    track += c10->fraction * std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    result.initial_turning_m = track;
  }
  if (settings.test == ManeuverTest::turn) {
    if (const auto c90 = first_crossing(change, 90.0, i0)) {
      result.advance_m = at_crossing(*c90, along);
      result.transfer_m = at_crossing(*c90, across);
    }
    if (const auto c180 = first_crossing(change, 180.0, i0)) {
      result.tactical_diameter_m = at_crossing(*c180, across);
    }
    // The steady circle: the last full turn of the run, if it is past the transient.
    const double end_change = change.back();
    if (end_change >= 540.0) {
      if (const auto from = first_crossing(change, end_change - 360.0, i0)) {
        result.steady_radius_m = fitted_radius(result.samples, from->index);
      }
    }
  }
  if (settings.test != ManeuverTest::zigzag && result.samples.back().t_s > settings.order_time_s) {
    result.steady_rot_degps = result.samples.back().r_degps;
    if (settings.test == ManeuverTest::step && std::abs(result.samples.back().r_degps) > 0.0) {
      result.steady_radius_m = std::abs(result.samples.back().v_mps /
                                        deg_to_rad(result.samples.back().r_degps));
    }
  }

  // IMO MSC.137(76) §5.3 criteria.
  const double l = type.length_m;
  const double abs_rudder = std::abs(rudder_deg);
  const double l_over_v = l / u;
  if (settings.test == ManeuverTest::turn) {
    const bool standard = near(abs_rudder, std::min(35.0, max_deg));
    result.criteria.push_back(criterion("advance", result.advance_m, 4.5 * l, "m", standard,
                                        "advance <= 4.5 L in the 35 deg (or maximum) rudder turn"));
    result.criteria.push_back(criterion("tactical_diameter", result.tactical_diameter_m, 5.0 * l,
                                        "m", standard,
                                        "tactical diameter <= 5 L in the 35 deg (or maximum) rudder turn"));
  }
  if (settings.test == ManeuverTest::zigzag) {
    const double h = settings.heading_change_deg;
    if (near(abs_rudder, 20.0) && near(h, 20.0)) {
      result.criteria.push_back(criterion("first_overshoot_20_20", result.overshoot1_deg, 25.0,
                                          "deg", true, "first overshoot <= 25 deg in the 20/20 zig-zag"));
    } else {
      const bool standard = near(abs_rudder, 10.0) && near(h, 10.0);
      result.criteria.push_back(criterion(
          "first_overshoot_10_10", result.overshoot1_deg, imo_first_overshoot_limit_deg(l_over_v),
          "deg", standard, "first overshoot in the 10/10 zig-zag <= 10 deg (L/V < 10 s), "
                           "5 + L/(2V) deg (10-30 s), 20 deg (L/V >= 30 s)"));
      result.criteria.push_back(criterion(
          "second_overshoot_10_10", result.overshoot2_deg, imo_second_overshoot_limit_deg(l_over_v),
          "deg", standard, "second overshoot in the 10/10 zig-zag <= 25 deg (L/V < 10 s), "
                           "17.5 + 0.75 L/V deg (10-30 s), 40 deg (L/V >= 30 s)"));
    }
  }
  result.criteria.push_back(criterion("initial_turning", result.initial_turning_m, 2.5 * l, "m",
                                      near(abs_rudder, 10.0),
                                      "track <= 2.5 L until the heading changed 10 deg with 10 deg rudder"));
  return result;
}

}  // namespace vw::vessel

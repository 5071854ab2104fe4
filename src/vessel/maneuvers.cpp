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
    case ManeuverTest::turn:
      return "turn";
    case ManeuverTest::zigzag:
      return "zigzag";
    case ManeuverTest::step:
      return "step";
  }
  return "?";
}

namespace {

// What the stages of a maneuver run share: the inputs, the approach and rudder as resolved, the
// vessel's state and orders, the zig-zag state and the record.
struct ManeuverRun {
  const VesselType& type;
  const ManeuverSettings& settings;
  const world::Environment& environment;
  double u;           // approach speed, m/s
  double max_deg;     // rudder limit
  double rudder_deg;  // ordered rudder, within the limit
  double side;        // the turn's sense: starboard +1
  double delta;       // |rudder|, rad
  double t_yaw;
  bool fixed_duration;
  double t_cap, dt;
  VesselState s;
  VesselOrders orders;
  std::vector<double>
      change{};  // heading change since the start, deg, positive in the turn's sense
  // Zig-zag state: which way the rudder is ordered (in the turn's sense), reversals so far, and
  // the extreme heading change since the last reversal.
  double zz_side = 1.0;
  int reversals = 0;
  double extreme = 0.0;
  bool extreme_passed = false;
  std::optional<double> settled_change{};  // heading change when the transient had died
  ManeuverResult result{};
};

void check_settings(const ManeuverSettings& settings) {
  if (!(settings.step_s > 0.0) || !(settings.max_substep_s > 0.0) || settings.order_time_s < 0.0) {
    throw std::invalid_argument("maneuver: step, sub-step must be > 0 and the order time >= 0");
  }
  if (settings.test == ManeuverTest::zigzag &&
      (!(settings.heading_change_deg > 0.0) || settings.rudder_deg == 0.0)) {
    throw std::invalid_argument("zig-zag needs a rudder angle != 0 and a heading change > 0");
  }
}

void record_sample(ManeuverRun& run, double t) {
  const VesselState& s = run.s;
  run.result.samples.push_back({std::round(t * 1e6) / 1e6, s.x_m, s.y_m,
                                core::wrap_360(rad_to_deg(s.heading_rad)), rad_to_deg(s.rot_radps),
                                rad_to_deg(s.rudder_rad), s.speed_mps});
}

// Steady straight approach: speed held by the engines, rudder amidships.
ManeuverRun start_approach(const VesselType& type, const ManeuverSettings& settings,
                           const world::Environment& environment) {
  const double u = settings.speed_mps > 0.0 ? settings.speed_mps : type.service_speed_mps;
  const double max_deg = rad_to_deg(type.rudder_max_rad);
  const double rudder_deg = std::clamp(settings.rudder_deg, -max_deg, max_deg);
  const double side = rudder_deg < 0.0 ? -1.0 : 1.0;
  const double delta = deg_to_rad(std::abs(rudder_deg));
  const double t_yaw = type.yaw_time_constant_s_by_speed(u);
  VesselState s;
  s.speed_mps = u;
  s.rpm_starboard = s.rpm_port = type.steady_speed_mps_by_rpm.inverse(u);
  VesselOrders orders{0.0, s.rpm_starboard, s.rpm_port};
  const bool fixed_duration = settings.duration_s > 0.0;
  const double t_cap = fixed_duration ? settings.duration_s : settings.order_time_s + 7200.0;
  ManeuverRun run{type,  settings, environment,    u,     max_deg,         rudder_deg, side,
                  delta, t_yaw,    fixed_duration, t_cap, settings.step_s, s,          orders};
  run.result.approach_speed_mps = u;
  run.result.rudder_deg = rudder_deg;
  record_sample(run, 0.0);
  run.change.push_back(0.0);
  return run;
}

// Zig-zag: the heading reaches ±h within the step from t: the part of the step up to that
// instant, where the rudder reverses (a discrete check at step ends would execute late by up to
// one step). The whole step otherwise.
double zigzag_first_part(const ManeuverRun& run, double t) {
  const ManeuverSettings& settings = run.settings;
  const double dt = run.dt;
  double dt_first = dt;
  if (settings.test == ManeuverTest::zigzag && t + 1e-9 >= settings.order_time_s) {
    const double e_now = run.change.back();
    const double rate = run.side * rad_to_deg(run.s.rot_radps);
    const double target = run.zz_side * settings.heading_change_deg;
    const double zz_side = run.zz_side;
    if ((zz_side > 0.0 ? e_now < target : e_now > target) && rate * zz_side > 0.0 &&
        (zz_side > 0.0 ? e_now + rate * dt >= target : e_now + rate * dt <= target)) {
      dt_first = std::clamp((target - e_now) / rate, 0.0, dt);
    }
  }
  return dt_first;
}

// The step from t: integrated to t + dt_first, then, after a zig-zag reversal there, the rest.
void advance_step(ManeuverRun& run, double t, double dt_first) {
  const ManeuverSettings& settings = run.settings;
  const double dt = run.dt;
  if (!advance_vessel(run.type, run.orders, run.environment, t, dt_first, settings.max_substep_s,
                      run.s)) {
    ++run.result.failed_steps;
  }
  if (dt_first < dt) {
    run.zz_side = -run.zz_side;
    ++run.reversals;
    run.extreme = settings.heading_change_deg;
    run.extreme_passed = false;
    run.orders.rudder_rad = run.side * run.zz_side * run.delta;
    if (!advance_vessel(run.type, run.orders, run.environment, t + dt_first, dt - dt_first,
                        settings.max_substep_s, run.s)) {
      ++run.result.failed_steps;
    }
  }
}

// Zig-zag book-keeping after a step that ended with heading change e: the overshoots, the
// reversals at step ends. True once the run is complete.
bool zigzag_complete(ManeuverRun& run, double e) {
  const double h = run.settings.heading_change_deg;
  // The overshoot after a reversal: how far the heading went past ±h before turning back.
  if (run.reversals > 0 && !run.extreme_passed) {
    const double beyond = run.zz_side < 0.0 ? e : -e;  // heading still going the old way
    if (beyond > run.extreme) {
      run.extreme = beyond;
    } else {
      run.extreme_passed = true;
      if (run.reversals == 1) run.result.overshoot1_deg = run.extreme - h;
      if (run.reversals == 2) run.result.overshoot2_deg = run.extreme - h;
    }
  }
  // Reached ±h exactly at a step end (advance_step handles crossings within a step).
  if ((run.zz_side > 0.0 && e >= h) || (run.zz_side < 0.0 && e <= -h)) {
    run.zz_side = -run.zz_side;
    ++run.reversals;
    run.extreme = run.zz_side < 0.0 ? e : -e;
    run.extreme_passed = false;
  }
  return !run.fixed_duration && run.reversals == 4;  // the 5th execute: both overshoots known
}

// Default end of a turn or step test: the yaw transient has died (8 T, e^-8 = 3e-4) and, for
// the turn, a full circle was sailed after that, so the fitted steady circle is free of the
// transient.
bool turn_complete(ManeuverRun& run, double t_next, double e) {
  const ManeuverSettings& settings = run.settings;
  const bool settled = t_next >= settings.order_time_s + 8.0 * run.t_yaw;
  if (settled && !run.settled_change) run.settled_change = e;
  const bool turned = settings.test == ManeuverTest::step ||
                      (run.settled_change && e >= 720.0 && e - *run.settled_change >= 370.0);
  return settled && turned;
}

// Step k: the rudder order, the integration, the sample, the end checks. False once the run is
// over.
bool maneuver_step(ManeuverRun& run, long k) {
  const ManeuverSettings& settings = run.settings;
  const double dt = run.dt;
  const double t = static_cast<double>(k) * dt;
  if (t + 1e-9 >= settings.order_time_s) {
    const double sense = settings.test == ManeuverTest::zigzag ? run.zz_side : 1.0;
    run.orders.rudder_rad = run.side * sense * run.delta;
  }
  advance_step(run, t, zigzag_first_part(run, t));
  const double t_next = static_cast<double>(k + 1) * dt;
  const double previous_psi = deg_to_rad(run.result.samples.back().psi_deg);
  run.change.push_back(run.change.back() +
                       run.side * rad_to_deg(core::wrap_pi(run.s.heading_rad - previous_psi)));
  record_sample(run, t_next);
  const double e = run.change.back();

  if (settings.test == ManeuverTest::zigzag && t_next > settings.order_time_s) {
    if (zigzag_complete(run, e)) return false;
  }
  if (!run.fixed_duration && settings.test != ManeuverTest::zigzag &&
      t_next > settings.order_time_s) {
    if (turn_complete(run, t_next, e)) return false;
  }
  return true;
}

// The sample of the rudder order: the figures are relative to its position and course.
std::size_t order_sample(const ManeuverRun& run) {
  const auto order_index =
      static_cast<std::size_t>(std::lround(run.settings.order_time_s / run.dt));
  return std::min(order_index, run.result.samples.size() - 1);
}

// Track sailed from the order until the heading changed 10 deg.
void measure_initial_turning(ManeuverRun& run, std::size_t i0) {
  const std::vector<ManeuverSample>& samples = run.result.samples;
  if (const auto c10 = first_crossing(run.change, 10.0, i0)) {
    double track = 0.0;
    for (std::size_t i = i0 + 1; i < c10->index; ++i) {
      track += std::hypot(samples[i].x_m - samples[i - 1].x_m, samples[i].y_m - samples[i - 1].y_m);
    }
    const auto& a = samples[c10->index - 1];
    const auto& b = samples[c10->index];
    track += c10->fraction * std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    run.result.initial_turning_m = track;
  }
}

// Turning circle: advance and transfer at 90 deg, tactical diameter at 180 deg, and the steady
// circle: the last full turn of the run, if it is past the transient.
void measure_turning_circle(ManeuverRun& run, std::size_t i0) {
  ManeuverResult& result = run.result;
  const double side = run.side;
  const double x0 = result.samples[i0].x_m, y0 = result.samples[i0].y_m;
  auto along = [&](std::size_t i) { return result.samples[i].y_m - y0; };
  auto across = [&](std::size_t i) { return side * (result.samples[i].x_m - x0); };
  auto at_crossing = [&](const Crossing& c, auto&& f) {
    return lerp(f(c.index - 1), f(c.index), c.fraction);
  };
  if (const auto c90 = first_crossing(run.change, 90.0, i0)) {
    result.advance_m = at_crossing(*c90, along);
    result.transfer_m = at_crossing(*c90, across);
  }
  if (const auto c180 = first_crossing(run.change, 180.0, i0)) {
    result.tactical_diameter_m = at_crossing(*c180, across);
  }
  const double end_change = run.change.back();
  if (end_change >= 540.0) {
    if (const auto from = first_crossing(run.change, end_change - 360.0, i0)) {
      result.steady_radius_m = fitted_radius(result.samples, from->index);
    }
  }
}

// Rate of turn at the end of a turn or step test; for the step, the radius it gives.
void measure_steady_turn(ManeuverRun& run) {
  ManeuverResult& result = run.result;
  const ManeuverSettings& settings = run.settings;
  if (settings.test != ManeuverTest::zigzag && result.samples.back().t_s > settings.order_time_s) {
    result.steady_rot_degps = result.samples.back().r_degps;
    if (settings.test == ManeuverTest::step && std::abs(result.samples.back().r_degps) > 0.0) {
      result.steady_radius_m =
          std::abs(result.samples.back().v_mps / deg_to_rad(result.samples.back().r_degps));
    }
  }
}

// IMO MSC.137(76) §5.3 criteria.
void add_imo_criteria(ManeuverRun& run) {
  ManeuverResult& result = run.result;
  const ManeuverSettings& settings = run.settings;
  const double max_deg = run.max_deg;
  const double l = run.type.length_m;
  const double abs_rudder = std::abs(run.rudder_deg);
  const double l_over_v = l / run.u;
  if (settings.test == ManeuverTest::turn) {
    const bool standard = near(abs_rudder, std::min(35.0, max_deg));
    result.criteria.push_back(criterion("advance", result.advance_m, 4.5 * l, "m", standard,
                                        "advance <= 4.5 L in the 35 deg (or maximum) rudder turn"));
    result.criteria.push_back(
        criterion("tactical_diameter", result.tactical_diameter_m, 5.0 * l, "m", standard,
                  "tactical diameter <= 5 L in the 35 deg (or maximum) rudder turn"));
  }
  if (settings.test == ManeuverTest::zigzag) {
    const double h = settings.heading_change_deg;
    if (near(abs_rudder, 20.0) && near(h, 20.0)) {
      result.criteria.push_back(criterion("first_overshoot_20_20", result.overshoot1_deg, 25.0,
                                          "deg", true,
                                          "first overshoot <= 25 deg in the 20/20 zig-zag"));
    } else {
      const bool standard = near(abs_rudder, 10.0) && near(h, 10.0);
      result.criteria.push_back(
          criterion("first_overshoot_10_10", result.overshoot1_deg,
                    imo_first_overshoot_limit_deg(l_over_v), "deg", standard,
                    "first overshoot in the 10/10 zig-zag <= 10 deg (L/V < 10 s), "
                    "5 + L/(2V) deg (10-30 s), 20 deg (L/V >= 30 s)"));
      result.criteria.push_back(
          criterion("second_overshoot_10_10", result.overshoot2_deg,
                    imo_second_overshoot_limit_deg(l_over_v), "deg", standard,
                    "second overshoot in the 10/10 zig-zag <= 25 deg (L/V < 10 s), "
                    "17.5 + 0.75 L/V deg (10-30 s), 40 deg (L/V >= 30 s)"));
    }
  }
  result.criteria.push_back(
      criterion("initial_turning", result.initial_turning_m, 2.5 * l, "m", near(abs_rudder, 10.0),
                "track <= 2.5 L until the heading changed 10 deg with 10 deg rudder"));
}

}  // namespace

ManeuverResult run_maneuver(const VesselType& type, const ManeuverSettings& settings,
                            const world::Environment& environment) {
  check_settings(settings);
  ManeuverRun run = start_approach(type, settings, environment);
  const auto n_steps = static_cast<long>(std::ceil(run.t_cap / run.dt - 1e-9));
  for (long k = 0; k < n_steps; ++k) {
    if (!maneuver_step(run, k)) break;
  }
  const std::size_t i0 = order_sample(run);
  measure_initial_turning(run, i0);
  if (settings.test == ManeuverTest::turn) measure_turning_circle(run, i0);
  measure_steady_turn(run);
  add_imo_criteria(run);
  return std::move(run.result);
}

}  // namespace vw::vessel

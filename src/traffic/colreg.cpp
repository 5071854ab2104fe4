#include "traffic/colreg.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace vw::traffic {
namespace {

// Bearing of b from a relative to a's heading, in (-pi, pi]: positive to starboard.
double relative_bearing_rad(const SeenHull& a, const SeenHull& b) {
  return core::wrap_pi(core::heading_of_rad(b.x_m - a.x_m, b.y_m - a.y_m) - a.heading_rad);
}

ClosestApproach approach_of(double dx, double dy, double dvx, double dvy) {
  const double v2 = dvx * dvx + dvy * dvy;
  const double t = v2 > 1e-12 ? -(dx * dvx + dy * dvy) / v2 : 0.0;
  return {std::hypot(dx + dvx * t, dy + dvy * t), t};
}

}  // namespace

const char* situation_name(Situation s) {
  switch (s) {
    case Situation::head_on:
      return "head_on";
    case Situation::crossing:
      return "crossing";
    case Situation::overtaking:
      return "overtaking";
    case Situation::none:
      break;
  }
  return "none";
}

ClosestApproach closest_approach(const SeenHull& a, const SeenHull& b) {
  return approach_of(b.x_m - a.x_m, b.y_m - a.y_m, b.east_mps - a.east_mps,
                     b.north_mps - a.north_mps);
}

double safe_passing_distance_m(const SeenHull& a, const SeenHull& b, const ColregSettings& s) {
  // Nearly parallel or reciprocal courses pass abeam: the beams and the passing clearance of
  // the lane behaviours. Crossing, a hull may point at the other: the half lengths count.
  const double course_difference = std::abs(core::wrap_pi(a.heading_rad - b.heading_rad));
  const double parallel = core::deg_to_rad(s.parallel_within_deg);
  if (course_difference < parallel || course_difference > M_PI - parallel)
    return 0.5 * (a.beam_m + b.beam_m) + passing_clearance_m(a.beam_m, b.beam_m);
  const double longer_m = std::max(a.length_m, b.length_m);
  const double clearance_m =
      std::max(s.min_passing_clearance_m, s.passing_clearance_lengths * longer_m);
  return 0.5 * (a.length_m + b.length_m) + clearance_m;
}

double safe_passing_distance_m(const SeenHull& a, double a_route_course_rad, const SeenHull& b,
                               double b_route_course_rad, const ColregSettings& s) {
  SeenHull a_on_route = a, b_on_route = b;
  a_on_route.heading_rad = a_route_course_rad;
  b_on_route.heading_rad = b_route_course_rad;
  return std::max(safe_passing_distance_m(a, b, s),
                  safe_passing_distance_m(a_on_route, b_on_route, s));
}

namespace {

// coming_up_from_abaft from the two relative bearings (of a as b sees it, of b as a sees it).
ComingUp coming_up_by_bearings(double bearing_of_a_rad, double bearing_of_b_rad,
                               const ColregSettings& s) {
  const double abaft = M_PI / 2.0 + core::deg_to_rad(s.abaft_beam_deg);
  if (std::abs(bearing_of_a_rad) > abaft) return ComingUp::a;  // abaft b's beam
  if (std::abs(bearing_of_b_rad) > abaft) return ComingUp::b;
  return ComingUp::neither;
}

// Rule 13: overtaking, the one coming up keeps out of the way.
void set_overtaking(ColregEncounter& e, ComingUp coming_up) {
  e.situation = Situation::overtaking;
  e.a_gives_way = coming_up == ComingUp::a;
  e.b_gives_way = !e.a_gives_way;
}

}  // namespace

ComingUp coming_up_from_abaft(const SeenHull& a, const SeenHull& b, const ColregSettings& s) {
  return coming_up_by_bearings(relative_bearing_rad(b, a), relative_bearing_rad(a, b), s);
}

ColregEncounter rejudged_engagement(const ColregEncounter& engaged, const SeenHull& a,
                                    const SeenHull& b, const ColregSettings& s) {
  ColregEncounter e = engaged;
  if (e.situation != Situation::crossing || e.cpa.time_s <= 0.0) return e;
  const ComingUp coming_up = coming_up_from_abaft(a, b, s);
  if (coming_up != ComingUp::neither) set_overtaking(e, coming_up);
  return e;
}

ColregEncounter judge_encounter(const SeenHull& a, const SeenHull& b, const ColregSettings& s) {
  ColregEncounter e;
  if (std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) > s.range_m) return e;
  e.cpa = closest_approach(a, b);
  if (e.cpa.time_s <= 0.0 || e.cpa.time_s > s.look_ahead_s ||
      e.cpa.distance_m >= safe_passing_distance_m(a, b, s)) {
    return e;
  }
  const double bearing_of_b = relative_bearing_rad(a, b);
  const double bearing_of_a = relative_bearing_rad(b, a);
  const double reciprocal = std::abs(core::wrap_pi(a.heading_rad - b.heading_rad - M_PI));
  const double within = core::deg_to_rad(s.head_on_within_deg);
  const ComingUp coming_up = coming_up_by_bearings(bearing_of_a, bearing_of_b, s);
  if (reciprocal < within && std::abs(bearing_of_b) < within && std::abs(bearing_of_a) < within) {
    e.situation = Situation::head_on;
    e.a_gives_way = e.b_gives_way = true;
  } else if (coming_up != ComingUp::neither) {
    set_overtaking(e, coming_up);
  } else {
    e.situation = Situation::crossing;
    // The one with the other on its starboard side; b exactly ahead: a has it to starboard.
    e.a_gives_way = bearing_of_b >= 0.0;
    e.b_gives_way = !e.a_gives_way;
  }
  return e;
}

double give_way_speed_mps(const SeenHull& own, const SeenHull& other, double free_speed_mps,
                          double safe_m, double look_ahead_s) {
  const double sog = std::hypot(own.east_mps, own.north_mps);
  // Along the course over ground when under way, else along the heading.
  const double ux = sog > 0.3 ? own.east_mps / sog : std::sin(own.heading_rad);
  const double uy = sog > 0.3 ? own.north_mps / sog : std::cos(own.heading_rad);
  const double dx = other.x_m - own.x_m, dy = other.y_m - own.y_m;
  for (int tenth = 10; tenth >= 0; --tenth) {
    const double v = free_speed_mps * tenth / 10.0;
    const ClosestApproach c =
        approach_of(dx, dy, other.east_mps - v * ux, other.north_mps - v * uy);
    // Clear when the approach is safe, over (drawing apart) or beyond the look-ahead.
    if (c.distance_m >= safe_m || c.time_s <= 0.0 || c.time_s > look_ahead_s) return v;
  }
  return -1.0;
}

}  // namespace vw::traffic

#include "ais/ais_reporting.h"

#include <algorithm>
#include <cmath>

namespace vw::ais {

using protocols::ais::NavStatus;

double class_a_interval_s(double sog_kn, bool changing_course, NavStatus status) {
  const bool stationary_status = status == NavStatus::kAtAnchor || status == NavStatus::kMoored;
  if (stationary_status) return sog_kn > 3.0 ? 10.0 : 180.0;
  if (sog_kn > 23.0) return 2.0;
  if (sog_kn > 14.0) return changing_course ? 2.0 : 6.0;
  return changing_course ? 10.0 / 3.0 : 10.0;
}

double class_b_interval_s(double sog_kn, bool cs_unit) {
  if (sog_kn <= 2.0) return 180.0;
  if (cs_unit) return 30.0;
  if (sog_kn > 23.0) return 5.0;
  if (sog_kn > 14.0) return 15.0;
  return 30.0;
}

bool is_changing_course(double rot_deg_per_min) {
  return std::abs(rot_deg_per_min) > kChangingCourseRot_deg_per_min;
}

NavStatus nav_status_from_motion(double sog_kn) {
  return sog_kn < kMooredBelow_kn ? NavStatus::kMoored : NavStatus::kUnderWayUsingEngine;
}

double ReportingRateGovernor::update(double t_s, double wanted_s) {
  if (current_s_ <= 0.0 || wanted_s <= current_s_) {
    current_s_ = wanted_s;
    waiting_ = false;
    return current_s_;
  }
  if (!waiting_) {
    waiting_ = true;
    longer_since_s_ = t_s;
    candidate_s_ = wanted_s;
  } else {
    candidate_s_ = std::min(candidate_s_, wanted_s);
  }
  if (t_s - longer_since_s_ >= kHoldTime_s - 1e-9) {
    current_s_ = candidate_s_;
    waiting_ = false;
  }
  return current_s_;
}

}  // namespace vw::ais

#pragma once
// AIS reporting intervals (ITU-R M.1371-5 Annex 1 §4.3, Tables 1 and 2) and the navigational
// status a transponder derives from its motion. Pure functions plus one small state machine
// for the "3-minute rule" (a longer interval is taken only after it has been warranted 3 min).
#include "protocols/ais_messages.h"

namespace vw::ais {

// Class A (Table 1). sog_kn: speed over ground; changing_course: see is_changing_course().
//   at anchor / moored, SOG ≤ 3 kn: 180 s;  at anchor / moored, SOG > 3 kn: 10 s
//   0–14 kn: 10 s, changing course 3⅓ s;  14–23 kn: 6 s, changing course 2 s;  > 23 kn: 2 s
double class_a_interval_s(double sog_kn, bool changing_course, protocols::ais::NavStatus status);

// Class B (Table 2). "CS" (carrier sense) units: SOG ≤ 2 kn 180 s, else 30 s. "SO" (SOTDMA)
// units: ≤ 2 kn 180 s, 2–14 kn 30 s, 14–23 kn 15 s, > 23 kn 5 s.
double class_b_interval_s(double sog_kn, bool cs_unit);

// Fixed stations (Table 2): base station 10 s, aid to navigation 180 s; static data (type 5,
// type 24 A/B) every 6 min.
inline constexpr double kBaseStationInterval_s = 10.0;
inline constexpr double kAidToNavigationInterval_s = 180.0;
inline constexpr double kStaticDataInterval_s = 360.0;

// "Changing course": our reading of the standard's undefined term (after IEC 61993-2, which
// uses the heading change over the last 30 s): the rate of turn exceeds 5° per 30 s.
inline constexpr double kChangingCourseRot_deg_per_min = 10.0;
bool is_changing_course(double rot_deg_per_min);

// Speed below which a class A unit reports itself moored (no nav-status input from the bridge).
inline constexpr double kMooredBelow_kn = 0.2;
protocols::ais::NavStatus nav_status_from_motion(double sog_kn);

// The 3-minute rule (M.1371-5 Annex 1 §4.3.1 note): a shorter interval is taken at once; a
// longer one only after the condition for it has lasted 3 min (the longest interval warranted
// during that time is then taken — i.e. the shortest warranted within the last 180 s applies).
class ReportingRateGovernor {
 public:
  static constexpr double kHoldTime_s = 180.0;
  // The interval to use at time t_s when the tables give `wanted_s` now.
  double update(double t_s, double wanted_s);
  double current_s() const { return current_s_; }

 private:
  double current_s_ = 0.0;  // 0: no report yet
  double longer_since_s_ = 0.0;
  double candidate_s_ = 0.0;  // the shortest interval wanted since longer_since_s_
  bool waiting_ = false;
};

}  // namespace vw::ais

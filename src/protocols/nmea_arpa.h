#pragma once
// NMEA 0183 (IEC 61162-1) sentences of a ship radar's target tracking (ARPA): TTM (tracked
// target message: range, bearing, course and speed, CPA/TCPA relative to own ship) and TLL
// (target latitude and longitude). Talker "RA" (radar/ARPA). Distances in nautical miles and
// speeds in knots (units field N); bearings and courses true (T).
#include <optional>
#include <string>
#include <string_view>

#include "core/geodesy.h"
#include "protocols/nmea0183.h"

namespace vw::protocols::nmea {

namespace talker {
inline constexpr std::string_view kRadar = "RA";
}  // namespace talker

// Target status: L lost (last report), Q acquiring (tentative), T tracking.
enum class TargetStatus : char { kLost = 'L', kAcquiring = 'Q', kTracking = 'T' };

struct TtmData {
  int target_number = 0;  // 0…99
  double distance_nm = 0;
  double bearing_true_deg = 0;
  double speed_kn = 0;
  double course_true_deg = 0;
  std::optional<double> cpa_nm;    // closest point of approach
  std::optional<double> tcpa_min;  // time to it; negative: already passed
  std::string name;                // free text ("" = none)
  TargetStatus status = TargetStatus::kTracking;
  bool reference_target = false;
  double utc_s = 0;
  char acquisition = 'A';  // A automatic, M manual, R reported
};
std::string encode_ttm(const TtmData& d, std::string_view talker = talker::kRadar,
                       const NmeaFormat& fmt = {});

struct TllData {
  int target_number = 0;  // 0…99
  core::GeoPoint position;
  std::string name;
  double utc_s = 0;
  TargetStatus status = TargetStatus::kTracking;
  bool reference_target = false;
};
std::string encode_tll(const TllData& d, std::string_view talker = talker::kRadar,
                       const NmeaFormat& fmt = {});

}  // namespace vw::protocols::nmea

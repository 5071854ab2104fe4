#pragma once
// The water a vessel needs where it is routed (docs/demand.md, "Depth and clearance"): depth
// for its draught plus an under-keel clearance, height for its air draught plus an air gap.
// enc2sumo lays deep-draught networks by the first, `vwsim demand` and the departure check
// route and refuse vessels by both; the rule is written here once.
namespace vw::core {

inline constexpr double kMinUnderKeelClearanceM = 0.5;
inline constexpr double kUnderKeelClearanceShare = 0.10;  // of the draught
inline constexpr double kAirGapM = 1.0;

// Draught + max(0.5 m, 10 % of the draught), to the centimetre.
double depth_needed_m(double draft_m);
// Air draught + 1 m, to the centimetre.
double height_needed_m(double air_draft_m);

}  // namespace vw::core

#include "core/route_clearance.h"

#include <algorithm>
#include <cmath>

namespace vw::core {
namespace {
double to_centimetre(double m) { return std::round(m * 100.0) / 100.0; }
}  // namespace

double depth_needed_m(double draft_m) {
  return to_centimetre(draft_m +
                       std::max(kMinUnderKeelClearanceM, kUnderKeelClearanceShare * draft_m));
}

double height_needed_m(double air_draft_m) { return to_centimetre(air_draft_m + kAirGapM); }

}  // namespace vw::core

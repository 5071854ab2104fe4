#include "scenario/grounding_check.h"

#include <cmath>

namespace vw::scenario {

std::optional<GroundingAt> GroundingCheck::touches(const vessel::VesselType& type,
                                                   const vessel::VesselState& state) const {
  const double half_m = 0.5 * type.length_m;
  const core::NetPoint bow{state.x_m + half_m * std::sin(state.heading_rad),
                           state.y_m + half_m * std::cos(state.heading_rad)};
  for (const core::NetPoint p : {bow, core::NetPoint{state.x_m, state.y_m}}) {
    const world::ChartAreaAt area = chart_->area_at(p);
    if (area.kind == world::ChartAreaKind::kLand) return GroundingAt{p, std::nullopt};
    if (area.kind != world::ChartAreaKind::kUncharted && area.drval1_m < type.draft_m) {
      return GroundingAt{p, area.drval1_m};
    }
  }
  return std::nullopt;
}

}  // namespace vw::scenario

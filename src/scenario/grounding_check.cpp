#include "scenario/grounding_check.h"

#include "vessel/hull_reference.h"

namespace vw::scenario {

std::optional<GroundingAt> GroundingCheck::touches(const vessel::VesselType& type,
                                                   const vessel::VesselState& state) const {
  const core::NetPoint bow = vessel::bow_position(type, state);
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

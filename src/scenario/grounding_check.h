#pragma once
// Groundings: a vessel is aground where the chart's depth under its bow or midships is less than
// its draught, or where either point is on land. Charted depth is DRVAL1 below the chart datum
// (world::ChartDepth); tide, squat and heel are not modelled, so this is the chart's
// conservative answer. Uncharted water (off the chart, gaps) never counts.
#include <memory>
#include <optional>

#include "vessel/vessel_state.h"
#include "vessel/vessel_type.h"
#include "world/chart_depth.h"

namespace vw::scenario {

struct GroundingAt {
  core::NetPoint where;
  std::optional<double> depth_m;  // nullopt: on land
};

class GroundingCheck {
 public:
  explicit GroundingCheck(std::shared_ptr<const world::ChartDepth> chart)
      : chart_(std::move(chart)) {}
  // Where the vessel touches bottom or land, if it does (the bow is tested first).
  std::optional<GroundingAt> touches(const vessel::VesselType& type,
                                     const vessel::VesselState& state) const;

 private:
  std::shared_ptr<const world::ChartDepth> chart_;
};

}  // namespace vw::scenario

#include "world/true_north_flow_field.h"

namespace vw::world {

FlowVector TrueNorthFlowField::at(double x_m, double y_m, double t_s) const {
  const FlowVector v = true_frame_->at(x_m, y_m, t_s);
  const core::EastNorth grid =
      core::true_to_grid({v.east_mps, v.north_mps}, plane_.true_north_grid_rad(x_m, y_m));
  return {grid.east, grid.north};
}

}  // namespace vw::world

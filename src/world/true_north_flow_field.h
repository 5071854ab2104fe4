#pragma once
// A flow whose directions a scenario gives from true north (a uniform wind or current, a grid
// file), turned into the net's grid where the model samples it: by the grid convergence of the
// place (core/true_north_plane.h).
#include <memory>

#include "core/true_north_plane.h"
#include "world/environment.h"

namespace vw::world {

class TrueNorthFlowField final : public FlowField {
 public:
  TrueNorthFlowField(std::shared_ptr<const FlowField> true_frame, core::TrueNorthPlane plane)
      : true_frame_(std::move(true_frame)), plane_(plane) {}
  FlowVector at(double x_m, double y_m, double t_s) const override;

 private:
  std::shared_ptr<const FlowField> true_frame_;
  core::TrueNorthPlane plane_;
};

}  // namespace vw::world

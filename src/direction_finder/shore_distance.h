#pragma once
// Distance from a point on the water to the nearest shore of the chart (docs/direction-finder.md
// "Multipath near land"): the world file's land edges, coastlines and shoreline constructions
// (world::shore_segments, what the distance meters range against), bucketed once in a grid so a
// bearing costs a look at the few segments within the multipath distance.
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "sensors/box_grid.h"
#include "world/world_file.h"

namespace vw::direction_finder {

class ShoreDistance {
 public:
  // Reads the world file (throws std::runtime_error naming it on a bad file); `search_m` is
  // the farthest distance anyone will ask about.
  ShoreDistance(const std::string& world_file, double search_m);
  explicit ShoreDistance(std::vector<world::ShoreSegment> segments, double search_m);
  // Distance to the nearest shore segment in the net frame, or a negative value when none is
  // within search_m.
  double distance_m(core::NetPoint p) const;
  std::size_t segments() const { return segments_.size(); }

 private:
  void index();
  std::vector<world::ShoreSegment> segments_;
  double search_m_;
  sensors::BoxGrid grid_;
};

}  // namespace vw::direction_finder

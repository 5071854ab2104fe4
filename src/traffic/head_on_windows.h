#pragma once
// A quick test before is_head_on's projection (head_on.h): for each vessel, boxes around the
// segments of its path that is_head_on projects another vessel onto (from its position, the
// range ahead). A vessel farther from all of them than both hulls need abeam projects at least
// that far off the path, so it is not head-on: is_head_on need not project it. Most pairs in
// range are such (other channels, the other lane of a river), and the projection walks every
// segment of the range.
#include <cstddef>
#include <vector>

#include "traffic/traffic_encounters.h"

namespace vw::traffic {

class HeadOnWindows {
 public:
  // The boxes of every vessel's window (is_head_on's range_m ahead of it).
  void build(const std::vector<EncounterVessel>& vessels, double range_m);

  // True when (x_m, y_m) lies farther than distance_m, by more than rounding, from every
  // segment of vessel i's window: is_head_on of vessel i against a vessel there is false.
  bool surely_off(std::size_t i, double x_m, double y_m, double distance_m) const;

 private:
  struct Box {
    double x_min_m, x_max_m, y_min_m, y_max_m;
  };
  static constexpr std::size_t kSegmentsPerBox = 4;
  std::vector<Box> boxes_;          // per vessel: its whole window, then its parts
  std::vector<std::size_t> first_;  // per vessel, its first box; one entry more at the end
};

}  // namespace vw::traffic

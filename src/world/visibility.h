#pragma once
// Visibility at sea (COLREG rule 19, docs/scenario.md): the scenario's `/environment`
// `visibility_m` and the weather events that change it, as a function of time. Uniform over the
// water: fog banks with edges are not modelled.
#include <limits>
#include <utility>
#include <vector>

namespace vw::world {

inline constexpr double kUnlimitedVisibility_m = std::numeric_limits<double>::infinity();
// The range a scenario may give (omit the key for unlimited visibility).
inline constexpr double kMinVisibility_m = 1.0;
inline constexpr double kMaxVisibility_m = 100000.0;
inline constexpr const char* kVisibilityRange =
    "metres one can see, 1 m (dense fog) to 100 km (clear air); leave it out for unlimited";

class VisibilitySchedule {
 public:
  explicit VisibilitySchedule(double initial_m = kUnlimitedVisibility_m) : initial_m_(initial_m) {}
  // Changes in time order: from t_s on the visibility is visibility_m (at once).
  void add(double t_s, double visibility_m) { changes_.emplace_back(t_s, visibility_m); }
  double at(double t_s) const;

 private:
  double initial_m_;
  std::vector<std::pair<double, double>> changes_;
};

}  // namespace vw::world

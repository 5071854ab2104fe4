# Traffic behaviours that need the other vessels: encounters, spacing, overtaking, head-on
# meetings, locks and bridges (docs/traffic-behaviours.md).
# Public interface: traffic_behaviours.h, traffic_encounters.h, waterway_structures.h,
# vessel_spacing.h. The other headers (head_on.h, head_on_windows.h, overtaking.h, colreg.h,
# farther_than.h, track_samples.h, merge_order.h, ...) are the behaviours' geometry and helpers
# (internal).
add_library(vw_traffic traffic_encounters.cpp traffic_behaviours.cpp waterway_structures.cpp
  vessel_spacing.cpp overtaking.cpp head_on.cpp head_on_windows.cpp colreg.cpp course_alteration.cpp
  open_water_manoeuvres.cpp pair_grid.cpp restricted_visibility.cpp crossing_conflict.cpp
  merge_order.cpp)
add_library(vw::traffic ALIAS vw_traffic)
target_include_directories(vw_traffic PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_traffic PUBLIC vw::vessel vw::pilot vw::options nlohmann_json::nlohmann_json
  PRIVATE vw::core)

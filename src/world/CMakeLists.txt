# The world vessels sail in: currents, wind, chart depth, the world geometry file of enc2sumo.
# Public interface: environment.h, flow_spec.h, chart_depth.h, world_file.h,
# magnetic_variation.h, visibility.h. The fields
# (river_current_field.h, grid_flow_field.h, gust_wind_field.h) are built through flow_spec.h.
add_library(vw_world environment.cpp river_current_field.cpp grid_flow_field.cpp
  gust_wind_field.cpp flow_spec.cpp chart_depth.cpp world_file.cpp true_north_flow_field.cpp
  magnetic_variation.cpp visibility.cpp)
add_library(vw::world ALIAS vw_world)
target_include_directories(vw_world PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_world PUBLIC vw::core vw::options nlohmann_json::nlohmann_json)

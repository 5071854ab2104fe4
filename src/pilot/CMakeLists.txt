# The route pilot (one vessel following its route) and the external helm (TraCI take-over).
# Public interface: every header (route_path.h, route_pilot.h, route_turn_check.h, external_helm.h,
# helm_parameter_gate.h).
add_library(vw_pilot route_path.cpp route_pilot.cpp route_turn_check.cpp external_helm.cpp
  helm_parameter_gate.cpp)
add_library(vw::pilot ALIAS vw_pilot)
target_include_directories(vw_pilot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_pilot PUBLIC vw::vessel vw::options PRIVATE vw::core)

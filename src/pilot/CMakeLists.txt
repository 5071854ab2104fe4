add_library(vw_pilot route_path.cpp route_pilot.cpp external_helm.cpp helm_parameter_gate.cpp vessel_spacing.cpp overtaking.cpp head_on.cpp)
add_library(vw::pilot ALIAS vw_pilot)
target_include_directories(vw_pilot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_pilot PUBLIC vw::core vw::vessel vw::options)

# One vessel: the Nomoto model, vessel types and their library, hull clearance, maneuvers.
# Public interface: every header.
add_library(vw_vessel nomoto_model.cpp maneuvers.cpp vessel_type_json.cpp vessel_library.cpp hull_clearance.cpp)
add_library(vw::vessel ALIAS vw_vessel)
target_include_directories(vw_vessel PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_vessel PUBLIC vw::core vw::world vw::options nlohmann_json::nlohmann_json)
target_compile_definitions(vw_vessel PRIVATE
  VW_VESSEL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/scenarios/vessel_types")

# AIS equipment: the vessels' and shore stations' transponders, reporting schedules, the VHF data
# link and the AIS outputs (docs/ais.md).
# Public interface: ais_system.h (build_ais_system; it includes ais_config.h, ais_output.h,
# ais_reporting.h, ais_static_data.h, ais_vdl.h). ais_chart_aids.h is internal.
file(GLOB ais_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vw_ais ${ais_sources})
add_library(vw::ais ALIAS vw_ais)
target_include_directories(vw_ais PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_ais PUBLIC vw::core vw::vessel vw::protocols vw::io vw::options
  nlohmann_json::nlohmann_json)

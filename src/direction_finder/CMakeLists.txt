# VHF direction finders (docs/direction-finder.md): the bearing error model, the $PVWDB
# sentence, the scenario keys and the step observer that takes the bearings. Public interface: every header.
file(GLOB direction_finder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vw_direction_finder ${direction_finder_sources})
add_library(vw::direction_finder ALIAS vw_direction_finder)
target_include_directories(vw_direction_finder PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_direction_finder PUBLIC vw::core vw::protocols vw::io vw::vessel vw::options vw::world vw::sensors
  nlohmann_json::nlohmann_json)

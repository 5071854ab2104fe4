# Shared basics: angles, geodesy, interpolation, seeded random streams, config errors, JSON reading.
# Public interface: every header.
add_library(vw_core
  assignment.cpp
  random_stream.cpp
  geodesy.cpp
  true_north_cache.cpp
  true_north_plane.cpp
  angles.cpp
  interpolation.cpp
  strict_number.cpp
  sumo_home.cpp
  config_json.cpp
  route_clearance.cpp)
add_library(vw::core ALIAS vw_core)
target_include_directories(vw_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_core PUBLIC vw::options nlohmann_json::nlohmann_json PRIVATE GDAL::GDAL)
# The SUMO installation found at build time, used when the user has not set SUMO_HOME.
set_source_files_properties(sumo_home.cpp PROPERTIES COMPILE_DEFINITIONS VW_SUMO_HOME="${VW_SUMO_HOME}")

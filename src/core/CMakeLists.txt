add_library(vw_core
  random_stream.cpp
  geodesy.cpp
  true_north_cache.cpp
  true_north_plane.cpp
  angles.cpp
  interpolation.cpp)
add_library(vw::core ALIAS vw_core)
target_include_directories(vw_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_core PUBLIC vw::options nlohmann_json::nlohmann_json PRIVATE GDAL::GDAL)

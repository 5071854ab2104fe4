# enc2sumo: charts (S-57 cells and OGR sources with S-57 class names) -> SUMO waterway network
# + world geometry. The library holds the conversion, the executable is a thin main.
find_package(PNG REQUIRED)

add_library(vw_converters
  enc2sumo/chart.cpp
  enc2sumo/s57_cell_files.cpp
  enc2sumo/corner_arcs.cpp
  enc2sumo/shared_starts.cpp
  enc2sumo/network.cpp
  enc2sumo/output.cpp
  enc2sumo/starboard_offset.cpp
  enc2sumo/render.cpp
  enc2sumo/convert.cpp)
add_library(vw::converters ALIAS vw_converters)
target_include_directories(vw_converters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vw_converters
  PUBLIC vw::core GDAL::GDAL
  PRIVATE vw::options nlohmann_json::nlohmann_json PNG::PNG)

add_executable(enc2sumo enc2sumo/main.cpp)
target_link_libraries(enc2sumo PRIVATE vw::converters vw::options)
install(TARGETS enc2sumo RUNTIME DESTINATION bin)

# Radar emulation: Embree scenes, echoes and artefacts, CAT240 video, PPI pictures (docs/radar.md).
# Public interface: radar_system.h (build_radar_system; it includes radar_scene.h,
# radar_section.h, radar_parameters.h, radar_video.h, radar_world.h, embree_handles.h).
# radar_physics.h and ppi_image.h are internal.
find_package(PNG REQUIRED)
file(GLOB radar_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vw_radar ${radar_sources})
add_library(vw::radar ALIAS vw_radar)
target_include_directories(vw_radar PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_radar
  PUBLIC vw::core vw::world vw::vessel vw::options embree nlohmann_json::nlohmann_json
  PRIVATE vw::protocols vw::io PNG::PNG)
# Lets the compiler if-convert float comparisons in the per-cell loops (vectorised); values are
# unchanged, only floating-point exception flags could differ.
target_compile_options(vw_radar PRIVATE -fno-trapping-math)

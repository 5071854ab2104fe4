# Navigation sensors and AIS equipment: one file per sensor, the scenario "sensors" section, the
# sensor-to-sentence glue. Globbed so sensor files (and the AIS ais_*.cpp files) join file by file.
file(GLOB sensor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(sensor_sources)  # the folder may still be empty
  add_library(vw_sensors ${sensor_sources})
  add_library(vw::sensors ALIAS vw_sensors)
  target_include_directories(vw_sensors PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(vw_sensors PUBLIC vw::core vw::world vw::vessel vw::protocols vw::io vw::options)
endif()
add_subdirectory(radar)

# Navigation sensors: one file per sensor, their error and failure models, the scenario "sensors"
# section, the sensor-to-sentence glue and the chart geometry they measure against. Globbed so
# sensor files join file by file.
# Public interface: navigation_observer.h (build_navigation_sensors), sensor_factory.h,
# failure_schedule.h (and the headers these include: sensor.h, sensors_section.h, nmea_outputs.h,
# sensor_build.h, ray_world.h, box_grid.h, depth_lookup.h, error_model.h). The single sensors
# are internal.
file(GLOB sensor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(sensor_sources)  # the folder may still be empty
  add_library(vw_sensors ${sensor_sources})
  add_library(vw::sensors ALIAS vw_sensors)
  target_include_directories(vw_sensors PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(vw_sensors PUBLIC vw::core vw::world vw::vessel vw::protocols vw::options
    nlohmann_json::nlohmann_json PRIVATE vw::io)
endif()

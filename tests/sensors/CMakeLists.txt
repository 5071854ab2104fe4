# Navigation sensor tests: every *_test.cpp of this folder in one executable.
file(GLOB sensor_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(sensor_tests)  # the folder may still be empty
  vw_add_test(sensors_test SOURCES ${sensor_tests} LIBS vw::sensors vw::io vw::vessel vw::world vw::core)
endif()

# End to end (navigation sensors): the own ship of scenarios/sensors_own_ship.json streams NMEA
# into a real gpsd over UDP, into TCP and IEC 61162-450 consumers; positions checked against
# truth.csv, and two runs with one seed give the same NMEA log.
add_test(NAME navigation_sensors_gpsd_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_gpsd_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/gpsd_run ${PROJECT_SOURCE_DIR})
set_tests_properties(navigation_sensors_gpsd_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 120
  LABELS realtime)  # gpsd reads the NMEA stream at 10x real time
set_tests_properties(navigation_sensors_gpsd_end_to_end PROPERTIES RESOURCE_LOCK example_scenario_ports)

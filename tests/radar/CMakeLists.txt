file(GLOB radar_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
vw_add_test(radar_test SOURCES ${radar_tests} LIBS vw::radar vw::protocols vw::world vw::core E2E "RadarCat240Tshark.*")

# End to end: the Chesapeake radar scenario through vwsim, real SUMO, UDP and tshark.
if(TARGET enc2sumo)
  set(radar_enc2sumo $<TARGET_FILE:enc2sumo>)
else()
  set(radar_enc2sumo enc2sumo)
endif()
add_test(NAME radar_chesapeake_scenario_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_radar_scenario.py
          $<TARGET_FILE:vwsim> ${radar_enc2sumo} ${CMAKE_CURRENT_BINARY_DIR}/chesapeake_run ${PROJECT_SOURCE_DIR})
set_tests_properties(radar_chesapeake_scenario_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 300)

# End to end: plots and tracks (CAT010, tracks CSV, TTM/TLL) of the Chesapeake radar scenario,
# decoded by tshark and pynmea2 and compared with truth.csv.
add_test(NAME radar_processing_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_radar_processing.py
          $<TARGET_FILE:vwsim> ${radar_enc2sumo} ${CMAKE_CURRENT_BINARY_DIR}/processing_run ${PROJECT_SOURCE_DIR})
set_tests_properties(radar_processing_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 600)

vw_add_test(vessel_test SOURCES nomoto_model_test.cpp vessel_type_json_test.cpp maneuvers_test.cpp
  LIBS vw::vessel vw::core)

# End to end: the vwsim maneuver command line, checked by an independent script.
add_test(NAME vwsim_maneuver_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_maneuver_cli.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/maneuver_cli ${PROJECT_SOURCE_DIR})

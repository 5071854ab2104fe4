vw_add_test(vw_direction_finder_test
  SOURCES df_bearing_model_test.cpp df_sentence_test.cpp df_config_test.cpp shore_distance_test.cpp
  LIBS vw::direction_finder)
add_dependencies(vw_direction_finder_test vwsim)  # for the end-to-end test below

# End to end: the demo waterway with AIS and two direction finders; bearings checked against the
# WGS 84 geodesic bearing to the truth, counts, voice calls, UDP, determinism and bad input.
add_test(NAME direction_finders_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_direction_finders.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/e2e ${PROJECT_SOURCE_DIR})
set_tests_properties(direction_finders_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}"
  TIMEOUT 300)

# End to end: the multipath near land on the Chesapeake chart (scenarios/df_chesapeake.json):
# bearing errors against the truth, binned by the sender's distance to the shore computed from
# the world file, against the documented σ model, and summary.json's multipath counters.
add_test(NAME direction_finders_multipath_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_df_multipath.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/e2e_multipath ${PROJECT_SOURCE_DIR})
set_tests_properties(direction_finders_multipath_end_to_end PROPERTIES
  ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 300)

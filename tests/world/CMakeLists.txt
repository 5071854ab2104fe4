vw_add_test(world_test SOURCES river_current_field_test.cpp grid_flow_field_test.cpp
  gust_wind_field_test.cpp flow_spec_test.cpp magnetic_variation_test.cpp LIBS vw::world vw::core)
vw_add_test(chart_depth_test SOURCES chart_depth_test.cpp LIBS vw::world vw::core)

# End to end: vwsim runs the demo net through real SUMO with a uniform current and wind, then a
# river current; an independent checker finds w_d·current + w_w·wind in truth.csv (ground minus
# water velocity) and recomputes the river profile itself.
add_test(NAME vwsim_current_and_wind_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_drift_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/drift_run ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_current_and_wind_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")

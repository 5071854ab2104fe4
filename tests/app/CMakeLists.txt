# End to end: vwsim report draws a run's and a sweep's plots (real SUMO, real gnuplot).
add_test(NAME vwsim_report
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/report ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_report PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" SKIP_RETURN_CODE 77)

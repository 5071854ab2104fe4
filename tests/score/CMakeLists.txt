vw_add_test(vw_score_test
  SOURCES scorer_test.cpp track_readers_test.cpp coverage_test.cpp sensor_coverage_test.cpp
  LIBS vw::score)

# End to end: a real run scored against its own truth and against copies a script perturbs
# (offset, duplicates, drops, false tracks, swapped numbers), as CSV, NMEA TLL/TTM (checked by
# pynmea2) and an ASTERIX CAT010/CAT062 pcap (checked by tshark).
add_test(NAME vwsim_score
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_score.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/e2e ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_score PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" SKIP_RETURN_CODE 77)

# AIS tests: every *_test.cpp of this folder in one executable.
file(GLOB ais_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
vw_add_test(ais_test SOURCES ${ais_tests} LIBS vw::ais vw::vessel vw::core E2E "AisEndToEnd.*")
add_dependencies(ais_test vwsim)  # the end-to-end test runs bin/vwsim

# End to end (class B static data): every vessel of the demo waterway is class B; a real gpsd with
# its default type 24 merging must name every vessel whose parts A and B the station received.
add_test(NAME ais_class_b_names_gpsd_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ais_class_b_names.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/class_b_names ${PROJECT_SOURCE_DIR})
set_tests_properties(ais_class_b_names_gpsd_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 120
  LABELS realtime)  # gpsd reads the AIS stream at 20x real time

# End to end, real time (issue 14): every AIS datagram leaves at its slot's time within the step,
# tagged with the slot's second; a real socket takes the arrival times, libais decodes.
add_test(NAME ais_slot_timing_real_time
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ais_slot_timing.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/slot_timing ${PROJECT_SOURCE_DIR})
set_tests_properties(ais_slot_timing_real_time PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}"
  TIMEOUT 120 RUN_SERIAL TRUE LABELS realtime)  # arrival times against the wall clock

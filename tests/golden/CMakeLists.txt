# Golden cases (docs/golden-cases.md): every committed scenario with a fixed seed and a short
# duration gives the same output files, byte for byte, as tests/golden/checksums.json.
add_test(NAME golden_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/golden_out ${PROJECT_SOURCE_DIR})
# The example scenarios send UDP to fixed loopback ports and bind a fixed NMEA TCP port.
set_tests_properties(golden_outputs PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 300
  RESOURCE_LOCK example_scenario_ports)

# Checks on the demo waterway sumo_net/demo: the net itself (sumolib) and an hour of real SUMO.
add_test(NAME demo_net_checks
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_demo_net.py ${PROJECT_SOURCE_DIR}/sumo_net/demo)
add_test(NAME demo_sumo_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_demo_run.py ${PROJECT_SOURCE_DIR}/sumo_net/demo)
set_tests_properties(demo_net_checks demo_sumo_run PROPERTIES
  ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}"
  TIMEOUT 120
  LABELS e2e)

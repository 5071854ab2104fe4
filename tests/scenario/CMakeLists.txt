vw_add_test(scenario_test SOURCES scenario_test.cpp scenario_values_test.cpp simulation_run_test.cpp
  step_worker_test.cpp real_time_pacer_test.cpp scenario_environment_test.cpp
  LIBS vw::scenario vw::sensors vw::vessel vw::world vw::core)
vw_add_test(scenario_events_test SOURCES scenario_events_test.cpp
  LIBS vw::scenario vw::sensors vw::vessel vw::core)
vw_add_test(real_time_priority_test SOURCES real_time_priority_test.cpp LIBS vw::scenario)
vw_add_test(departure_check_test SOURCES departure_check_test.cpp LIBS vw::scenario vw::vessel vw::core)
# End to end: scheduled events (GPS dropout, wind change, take-over with 20 deg rudder, hand-back,
# a take-over that waits, --threads 2) in real SUMO runs of the own-ship sensor scenario, ~7 s.
add_test(NAME vwsim_scheduled_events
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_scheduled_events.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/scheduled_events ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_scheduled_events PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")

# End to end: vwsim runs the embedded default scenario through real SUMO for the full hour,
# then an independent checker reads truth.csv and summary.json.
add_test(NAME vwsim_default_scenario_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_default_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/default_run ${PROJECT_SOURCE_DIR})
add_test(NAME vwsim_bad_input
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/bad_input ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_default_scenario_end_to_end vwsim_bad_input
  PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")

add_test(NAME vwsim_od_demand_on_chesapeake
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_od_demand.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/od_demand ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_od_demand_on_chesapeake PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")

# The worker thread (pilots, models, outputs beside SUMO's calls) changes no output: the default
# scenario and the AIS scenario (sensor outputs) give the same files with one thread and two.
add_test(NAME vwsim_threads_identical_default
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_threads_identical.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/threads_default default 1200)
add_test(NAME vwsim_threads_identical_ais
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_threads_identical.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/threads_ais
          ${PROJECT_SOURCE_DIR}/scenarios/ais_demo.json 600)
# Locks and bridges, and open-water COLREG (the traffic decisions the worker takes ahead).
add_test(NAME vwsim_threads_identical_structures
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_threads_identical.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/threads_structures
          ${PROJECT_SOURCE_DIR}/scenarios/structures_demo.json 600)
add_test(NAME vwsim_threads_identical_bay
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_threads_identical.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/threads_bay
          ${PROJECT_SOURCE_DIR}/scenarios/bay_dense.json 600)
set_tests_properties(vwsim_threads_identical_default vwsim_threads_identical_ais
  vwsim_threads_identical_structures vwsim_threads_identical_bay
  PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")

# End to end (issue 6, "done when"): scenarios/ownship_coastal.json on the Chesapeake chart net,
# about 90 AIS vessels, two AIS shore stations and a fully equipped own ship stream NMEA, !AIVDO and
# !AIVDM to one UDP port; a real gpsd reads it (10x real time, 18 s); own-ship fixes, the AIS
# reports of >= 50 MMSIs and the sounder's depth against truth.csv and the chart. Free ports.
add_test(NAME ownship_coastal_gpsd_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ownship_coastal_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/ownship_coastal_run ${PROJECT_SOURCE_DIR})
set_tests_properties(ownship_coastal_gpsd_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 120
  LABELS realtime)

add_test(NAME vwsim_mooring_and_groundings
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mooring_and_groundings.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/mooring_groundings ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_mooring_and_groundings PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")

# Real-time mode: pacing against the wall clock, stamps, scheduling policy (check_real_time.py).
add_test(NAME vwsim_real_time
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_real_time.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/real_time ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_real_time PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")
# Pacing is checked against the wall clock: run it alone, not beside two other busy tests.
set_tests_properties(vwsim_real_time PROPERTIES RUN_SERIAL TRUE LABELS realtime)

# End to end: every direction written is from true north (docs/frames.md): truth course on the
# Chesapeake and demo nets, radar echo azimuths read by tshark, AIS decoded by gpsdecode.
add_test(NAME vwsim_true_north_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_true_north.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/true_north ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_true_north_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 600
  RESOURCE_LOCK example_scenario_ports)

# Faults during a run (docs/faults.md): SIGTERM/SIGINT/SIGHUP mid-run, a full disk (a small
# tmpfs, or a file-size limit without the right to mount), a bad late section; every kind of
# output (truth, AIS and NMEA logs, radar pcap and PPI) stays NAME.partial unless the run completed.
add_test(NAME vwsim_run_faults
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_run_faults.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/run_faults ${PROJECT_SOURCE_DIR})
# Mutation test: 200 generated variants of the committed scenarios, each a clean error before any
# output or a complete run; never a hang, crash or uncaught exception (2 at a time, a few minutes).
add_test(NAME vwsim_scenario_mutants
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_scenario_mutants.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/scenario_mutants ${PROJECT_SOURCE_DIR} 200)
set_tests_properties(vwsim_run_faults vwsim_scenario_mutants PROPERTIES
  ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 900)
set_tests_properties(vwsim_scenario_mutants PROPERTIES LABELS "e2e;slow" RESOURCE_LOCK example_scenario_ports)

# End to end (issue 19, depth on the net): the feeder OD table on the Chesapeake chart converted
# with deep-draught classes: routes by depth checked with sumolib and duarouter, the hour run
# with 0 groundings and every position of a vessel deeper than 5 m in water at least its draught
# deep (GDAL/OGR on the world file). About a minute on a quiet machine.
add_test(NAME vwsim_od_feeders_keep_to_deep_water
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_od_feeders_depth.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/od_feeders ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_od_feeders_keep_to_deep_water PROPERTIES
  ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 600 LABELS "e2e;slow")

# End to end: every committed scenario that no golden case runs (the 20-site surveillance
# scenarios, the dense bay, radar processing, direction finders) starts and runs 3 s with SUMO
# accepting all its routes, ~25 s.
add_test(NAME vwsim_every_scenario_starts
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_every_scenario_starts.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/every_scenario_starts ${PROJECT_SOURCE_DIR})
# Its scenarios send to the UDP ports that other tests listen on.
set_tests_properties(vwsim_every_scenario_starts PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}"
  TIMEOUT 600 RESOURCE_LOCK example_scenario_ports)

# SUMO at a coarser step than the model (time.sumo_step_s): the same departures within one SUMO
# step, and with a TraCI client the fallback to SUMO every step, positions within 1 m and 1°.
add_test(NAME vwsim_sumo_step
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sumo_step.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/sumo_step ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_sumo_step PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 300)

# End to end (issue 19): a route file whose vTypes are shorter than their vessel types; SUMO gets
# the library's sizes before the first step, with a warning each: no departure collision, and the
# truth of the committed route file, byte for byte. About 2 s.
add_test(NAME vwsim_vtype_sizes_from_the_library
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vtype_size_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/vtype_sizes ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_vtype_sizes_from_the_library PROPERTIES
  ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 300 LABELS "e2e")

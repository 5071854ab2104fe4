vw_add_test(traffic_test SOURCES traffic_behaviours_test.cpp waterway_structures_test.cpp overtaking_test.cpp
  pair_grid_test.cpp colreg_test.cpp course_alteration_test.cpp restricted_visibility_test.cpp
  crossing_conflict_test.cpp head_on_windows_test.cpp track_samples_test.cpp
  farther_than_test.cpp merge_order_test.cpp
  LIBS vw::traffic vw::pilot vw::vessel vw::core)

# Locks and bridges on the demo net with real SUMO: queues at the closed bridge, lock capacity.
add_test(NAME vwsim_structures_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_structures_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/structures_run ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_structures_end_to_end PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")

# COLREG rule 19: the default scenario with 800 m fog from 300 s to 800 s; safe speeds from the
# type files, the counter, normal speed after the fog (about 10 s).
add_test(NAME vwsim_restricted_visibility_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_restricted_visibility_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/restricted_visibility_run
          ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_restricted_visibility_end_to_end PROPERTIES
  ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")

# Issue 19: the default scenario for an hour with seeds 1-3 has no collisions (40-80 s).
add_test(NAME vwsim_default_no_collisions
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_default_seeds.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/default_seeds)
set_tests_properties(vwsim_default_no_collisions PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}"
  LABELS "e2e;slow")

# Issue 19: the dense open-water bay (scenarios/bay_dense.json, > 200 vessels on crossing
# tracks) for an hour: no hull ever overlaps another; prints the CPA histograms (about 100 s).
# Passes since a crossing that turns into overtaking is re-judged (docs/traffic-behaviours.md
# "Roles re-judged"); the bay's demand does not depend on the seed, and copies of it with other
# wind or current still give collisions: a guard of this one scenario, not of the rules at large.
add_test(NAME vwsim_bay_dense_no_collisions
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bay_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/bay_dense ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_bay_dense_no_collisions PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}"
  LABELS "e2e;slow")

# Issue 19: the traffic of scenarios/coastal_surveillance_20_sites.json (1,881 vessels in
# columns 123 m apart) for its 600 s without radars: no collisions (about 70 s).
add_test(NAME vwsim_coastal_surveillance_no_collisions
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coastal_surveillance_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/coastal_surveillance
          ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_coastal_surveillance_no_collisions PROPERTIES
  ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" LABELS "e2e;slow")

# Issue 19: the same traffic for the hour: no collision at the merges and crossings (before the
# merge rule: 9 there, at -e23 x e21 and -e4 x e0), only the queues' `following` ones are left
# (about 70 s).
add_test(NAME vwsim_coastal_surveillance_hour_merges
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coastal_surveillance_run.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/coastal_surveillance_hour
          ${PROJECT_SOURCE_DIR} 3600)
set_tests_properties(vwsim_coastal_surveillance_hour_merges PROPERTIES
  ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" LABELS "e2e;slow")

# The default scenario is embedded in the program; paths in it resolve against scenarios/.
file(READ ${PROJECT_SOURCE_DIR}/scenarios/default.json VW_DEFAULT_SCENARIO_JSON)
set(VW_DEFAULT_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/scenarios)
configure_file(default_scenario_text.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/scenario/default_scenario_text.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/default.json)

add_library(vw_scenario scenario.cpp demand_vessel_ids.cpp simulation_run.cpp step_observers.cpp od_demand.cpp traffic_encounters.cpp real_time_pacer.cpp step_worker.cpp grounding_check.cpp
  sweep_spec.cpp sweep_results.cpp sweep_progress.cpp sweep_local.cpp sweep_slurm.cpp)
add_library(vw::scenario ALIAS vw_scenario)
# Traffic behaviours that need the other vessels: overtaking, head-on, locks and bridges.
target_sources(vw_scenario PRIVATE traffic_behaviours.cpp waterway_structures.cpp)
# Scheduled events of the scenario format (docs/scenario.md).
target_sources(vw_scenario PRIVATE scenario_events.cpp scheduled_helm.cpp scheduled_weather.cpp real_time_priority.cpp)
target_include_directories(vw_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(vw_scenario PUBLIC vw::core vw::world vw::vessel vw::pilot vw::coupling vw::io vw::sensors vw::radar vw::options)

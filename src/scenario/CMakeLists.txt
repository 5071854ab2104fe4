# The default scenario is embedded in the program; paths in it resolve against scenarios/.
file(READ ${PROJECT_SOURCE_DIR}/scenarios/default.json VW_DEFAULT_SCENARIO_JSON)
set(VW_DEFAULT_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/scenarios)
configure_file(default_scenario_text.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/scenario/default_scenario_text.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/default.json)

# Public interface: scenario.h, simulation_run.h (with run_summary.h), od_demand.h. The run loop's
# own pieces (run_loop, vessel, traci_orders, sumo_vessel_types, run_summary_json) are internal.
add_library(vw_scenario scenario.cpp demand_vessel_ids.cpp simulation_run.cpp run_loop.cpp run_summary_json.cpp sumo_vessel_types.cpp
  traci_orders.cpp web_link.cpp web_sensor_link.cpp added_events.cpp step_observers.cpp od_demand.cpp real_time_pacer.cpp step_worker.cpp grounding_check.cpp
  waterway_net.cpp departure_check.cpp)
add_library(vw::scenario ALIAS vw_scenario)
# Scheduled events of the scenario format (docs/scenario.md).
target_sources(vw_scenario PRIVATE scenario_events.cpp scheduled_helm.cpp scheduled_weather.cpp real_time_priority.cpp)
target_include_directories(vw_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(vw_scenario PUBLIC vw::world vw::vessel vw::pilot vw::coupling vw::sensors vw::options
  nlohmann_json::nlohmann_json PRIVATE vw::core vw::io vw::traffic vw::ais vw::radar vw::direction_finder vw::web)

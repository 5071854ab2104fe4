# vwsim, the command line: run, maneuver, sweep, report, score, demand, view.
add_executable(vwsim vwsim_main.cpp maneuver_command.cpp sweep_command.cpp report_command.cpp demand_command.cpp
  score_command.cpp score_sensor_coverage.cpp stop_signals.cpp web_run.cpp view_command.cpp view_sensors.cpp)
target_link_libraries(vwsim PRIVATE vw::scenario vw::sweep vw::core vw::world vw::vessel vw::coupling vw::io
  vw::score vw::web vw::ais vw::radar vw::options nlohmann_json::nlohmann_json)

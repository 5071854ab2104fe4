# vwsim, the command line: run, maneuver, sweep, report, demand.
add_executable(vwsim vwsim_main.cpp maneuver_command.cpp sweep_command.cpp report_command.cpp demand_command.cpp
  stop_signals.cpp)
target_link_libraries(vwsim PRIVATE vw::scenario vw::sweep vw::core vw::world vw::vessel vw::coupling vw::io
  vw::options nlohmann_json::nlohmann_json)

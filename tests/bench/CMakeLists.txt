# Benchmarks print figures; they are built with the tests but not run by CTest.
if(VW_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(vw_model_bench model_bench.cpp)
  target_link_libraries(vw_model_bench PRIVATE vw::vessel vw::pilot vw::world vw::options
    benchmark::benchmark)
  target_compile_definitions(vw_model_bench PRIVATE VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(vw_coupling_bench coupling_bench.cpp)
  target_link_libraries(vw_coupling_bench PRIVATE vw::scenario vw::options)
  target_compile_definitions(vw_coupling_bench PRIVATE VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(vw_radar_bench radar_bench.cpp radar_fleet.cpp)
  target_link_libraries(vw_radar_bench PRIVATE vw::radar vw::protocols vw::core vw::options)
  target_compile_definitions(vw_radar_bench PRIVATE VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(vw_radar_processing_bench radar_processing_bench.cpp)
  target_link_libraries(vw_radar_processing_bench PRIVATE vw::radar vw::core vw::options)
  target_compile_definitions(vw_radar_processing_bench PRIVATE VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(vw_ais_bench ais_bench.cpp)
  target_link_libraries(vw_ais_bench PRIVATE vw::ais vw::core vw::options)
  target_compile_definitions(vw_ais_bench PRIVATE VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(vw_sensors_bench sensors_bench.cpp)
  target_link_libraries(vw_sensors_bench PRIVATE vw::sensors vw::ais vw::core vw::options)
  target_compile_definitions(vw_sensors_bench PRIVATE VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(vw_chart_depth_bench chart_depth_bench.cpp)
  target_link_libraries(vw_chart_depth_bench PRIVATE vw::world vw::core vw::options)
  target_compile_definitions(vw_chart_depth_bench PRIVATE VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(VW_BUILD_BENCHMARKS)
  add_executable(vw_score_bench score_bench.cpp)
  target_link_libraries(vw_score_bench PRIVATE vw::score vw::options)
endif()

if(VW_BUILD_BENCHMARKS)
  # The web station: server CPU for 5,000 vessels to 3 clients; `serve` mode for the page bench.
  find_package(Boost 1.74 REQUIRED CONFIG)
  add_executable(vw_web_bench web_bench.cpp)
  target_link_libraries(vw_web_bench PRIVATE vw::web vw::vessel Boost::headers Threads::Threads)
endif()

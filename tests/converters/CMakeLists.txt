# enc2sumo tests: conversions of the real NOAA cells and the Inland ENC fixture, checked against
# the source charts (read here independently with GDAL), SUMO, and duarouter.
vw_add_test(converters_test SOURCES enc2sumo_test.cpp chart_test.cpp chart_damage_test.cpp
  LIBS vw::converters vw::core GDAL::GDAL
  E2E "Enc2sumo*")  # these run enc2sumo and netconvert
add_dependencies(converters_test enc2sumo)
target_compile_definitions(converters_test PRIVATE
  VW_ENC2SUMO="$<TARGET_FILE:enc2sumo>"
  VW_CONVERTERS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VW_CONVERTERS_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/nets")
vw_add_test(converters_lane_geometry_test SOURCES lane_geometry_test.cpp LIBS vw::converters)
vw_add_test(converters_shared_starts_test SOURCES shared_starts_test.cpp LIBS vw::converters)

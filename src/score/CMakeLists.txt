# Scoring a system under test's tracks against the run's truth (`vwsim score`, docs/score.md).
# Public interface: every header.
file(GLOB score_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vw_score ${score_sources})
add_library(vw::score ALIAS vw_score)
target_include_directories(vw_score PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_score PUBLIC vw::core vw::io vw::options vw::radar nlohmann_json::nlohmann_json)

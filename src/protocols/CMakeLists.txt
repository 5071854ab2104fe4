# Pure encoders (NMEA 0183, AIS, ASTERIX CAT240): no I/O, no simulation state.
# Public interface: every header.
file(GLOB protocol_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(protocol_sources)  # the folder may still be empty
  add_library(vw_protocols ${protocol_sources})
  add_library(vw::protocols ALIAS vw_protocols)
  target_include_directories(vw_protocols PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(vw_protocols PUBLIC vw::core vw::options)
endif()

# Sinks and logs: UDP, TCP, files, pcap, truth CSV.
# Public interface: every header.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(io_sources)  # the folder may still be empty
  add_library(vw_io ${io_sources})
  add_library(vw::io ALIAS vw_io)
  target_include_directories(vw_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(vw_io PUBLIC vw::options Threads::Threads)
endif()

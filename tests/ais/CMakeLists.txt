# AIS tests: every *_test.cpp of this folder in one executable.
file(GLOB ais_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
vw_add_test(ais_test SOURCES ${ais_tests} LIBS vw::ais vw::vessel vw::core E2E "AisEndToEnd.*")
add_dependencies(ais_test vwsim)  # the end-to-end test runs bin/vwsim

file(GLOB protocol_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(protocol_tests)  # the folder may still be empty
  vw_add_test(protocols_test SOURCES ${protocol_tests} LIBS vw::protocols vw::io vw::core E2E "Cat240Tshark.*:Cat010Tshark.*")
endif()

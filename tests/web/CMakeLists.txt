# The browser station (src/web): unit tests of its pieces, the API end to end with real SUMO,
# and the page in Debian's chromium driven by puppeteer-core (from the build's npm folder).
find_package(Boost 1.74 REQUIRED CONFIG)
vw_add_test(web_test SOURCES run_token_test.cpp helm_request_test.cpp web_station_test.cpp
  instructor_desk_test.cpp ais_report_decoder_test.cpp radar_picture_test.cpp
  cat240_pcap_index_test.cpp ais_log_replay_test.cpp sensor_replay_test.cpp state_json_test.cpp
  LIBS vw::web vw::vessel vw::pilot vw::core vw::protocols vw::io Boost::headers)

add_test(NAME vwsim_web_api
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_web_api.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/web_api ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_web_api PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 300)

find_program(VW_NODE node)
if(VW_NODE)
  # The chesapeake chart (enc2sumo's world file of NOAA's US4MD81M) under the vessels.
  add_test(NAME vwsim_web_browser
    COMMAND ${VW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_station.js
            $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/browser
            ${PROJECT_SOURCE_DIR}/scenarios/chesapeake.json 1000)
  set_tests_properties(vwsim_web_browser PROPERTIES
    ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME};NODE_PATH=${VW_WEB_NPM_DIR}/node_modules" TIMEOUT 400
    LABELS "e2e;slow")  # 80-90 s: the Chesapeake chart and a 900 s run, partly paced
  # vwsim view of a short run of the default scenario: the time slider in the browser.
  add_test(NAME vwsim_web_view_browser
    COMMAND ${VW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_view.js
            $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/view_browser
            ${PROJECT_SOURCE_DIR}/scenarios/default.json)
  set_tests_properties(vwsim_web_view_browser PROPERTIES
    ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME};NODE_PATH=${VW_WEB_NPM_DIR}/node_modules" TIMEOUT 300)
endif()

add_test(NAME vwsim_web_instructor
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_web_instructor.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/web_instructor ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_web_instructor PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 300)
# The sensors on the page's API: AIS as a shore station received it, radar video, plots, tracks.
add_test(NAME vwsim_web_sensors
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_web_sensors.py
          $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/web_sensors ${PROJECT_SOURCE_DIR})
set_tests_properties(vwsim_web_sensors PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" TIMEOUT 300)
if(VW_NODE)
  add_test(NAME vwsim_web_browser_sensors
    COMMAND ${VW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_sensors.js
            $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/browser_sensors ${PROJECT_SOURCE_DIR})
  set_tests_properties(vwsim_web_browser_sensors PROPERTIES
    ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME};NODE_PATH=${VW_WEB_NPM_DIR}/node_modules" TIMEOUT 400
    LABELS "e2e;slow")
endif()
if(VW_NODE)
  # vwsim view of a run with AIS (two stations, a base station, an aid) and a video radar.
  add_test(NAME vwsim_web_view_sensors
    COMMAND ${VW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_view_sensors.js
            $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/view_sensors ${PROJECT_SOURCE_DIR})
  set_tests_properties(vwsim_web_view_sensors PROPERTIES
    ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME};NODE_PATH=${VW_WEB_NPM_DIR}/node_modules" TIMEOUT 400
    LABELS "e2e;slow")  # 45 s alone, 70 s beside another browser test
endif()

# The browser tests wait on a real chromium's page (its workers, its polls): beside another
# test they have failed on this 2-core machine while passing alone in 8-20 s (the sensor replay's
# overlay never drawn, a list not yet filled), so each gets the machine to itself.
if(VW_NODE)
  set_tests_properties(vwsim_web_browser vwsim_web_view_browser vwsim_web_browser_sensors
    vwsim_web_view_sensors PROPERTIES RUN_SERIAL TRUE)
endif()

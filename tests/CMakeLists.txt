include(GoogleTest)

# Every test has one label, so that one kind can be run alone:
#   unit      GoogleTest cases, in-process and quick: `ctest -L unit` is the fast loop
#   e2e       starts real programs (vwsim, SUMO, enc2sumo, tshark, gpsd) and checks their output
#   slurm     e2e that starts its own Slurm daemons
#   gui       e2e that needs a display (sumo-gui under Xvfb)
#   realtime  e2e paced to the wall clock, sensitive to a busy host
# add_test() tests name slurm, gui or realtime where they are defined; the rest get e2e here:
# add_test(NAME ...) in the test folders labels its test e2e, and a set_tests_properties(...
# LABELS slurm) after it replaces that. (CMake 3.25 cannot set a test's properties from a
# parent folder, so a catch-all after add_subdirectory() is not possible.)
function(add_test)
  _add_test(${ARGV})
  if(ARGV0 STREQUAL "NAME")
    set_tests_properties(${ARGV1} PROPERTIES LABELS e2e)
  endif()
endfunction()

# vw_add_test(NAME SOURCES... LIBS ... [E2E GTEST_FILTER]): one GoogleTest executable, tests
# discovered by CTest and labelled unit, except the cases matching E2E (a --gtest_filter list,
# "Suite.*:Other.*"): those start real programs, take seconds and get e2e.
function(vw_add_test name)
  cmake_parse_arguments(ARG "" "E2E" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock vw::options)
  target_compile_definitions(${name} PRIVATE
    VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VW_BINARY_DIR="${PROJECT_BINARY_DIR}"
    VW_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  if(ARG_E2E)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${ARG_E2E}"
      PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" LABELS unit)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${ARG_E2E}"
      PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" LABELS e2e)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" LABELS unit)
  endif()
endfunction()

# Every tests/<folder> with a CMakeLists.txt mirrors a src/ folder (or converters/, sumo_net/),
# except golden/ (whole runs of the committed scenarios) and bench/ (benchmarks).
file(GLOB test_folders LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder ${test_folders})
  get_filename_component(folder_name ${folder} NAME)
  if(folder_name STREQUAL "converters" AND NOT VW_BUILD_CONVERTERS)
    continue()
  endif()
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

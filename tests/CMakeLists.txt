include(GoogleTest)

# vw_add_test(NAME SOURCES... LIBS ...): one GoogleTest executable, tests discovered by CTest.
function(vw_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock vw::options)
  target_compile_definitions(${name} PRIVATE
    VW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VW_BINARY_DIR="${PROJECT_BINARY_DIR}"
    VW_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}")
endfunction()

# Every tests/<folder> with a CMakeLists.txt mirrors a src/ folder (or converters/, sumo_net/);
# tests/bench holds the benchmarks.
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

cmake_minimum_required(VERSION 3.25)
project(VirtualWaterway VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(VW_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VW_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(VW_BUILD_CONVERTERS "Build enc2sumo (chart to SUMO network)" ON)
option(VW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VW_WARNINGS_AS_ERRORS "Fail the build on any compiler warning (.ci/setup turns it on in CI)" OFF)

# Warnings and sanitizers apply to our own targets only, through this interface target.
add_library(vw_options INTERFACE)
add_library(vw::options ALIAS vw_options)
target_compile_options(vw_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(VW_WARNINGS_AS_ERRORS)
  # GCC 12 warns -Wrestrict inside libstdc++ for `"text" + std::string` (GCC bug 105329, a
  # false positive): it stays a warning, every other warning fails the build.
  target_compile_options(vw_options INTERFACE -Werror -Wno-error=restrict)
endif()
if(VW_SANITIZE)
  target_compile_options(vw_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(vw_options INTERFACE -fsanitize=address,undefined)
endif()

set(SUMO_DIR /usr/share/sumo/cmake CACHE PATH "Where SUMOConfig.cmake lives")
find_package(SUMO REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)

# Where the SUMO installation lives, passed to code that starts SUMO.
set(VW_SUMO_HOME /usr/share/sumo CACHE PATH "SUMO_HOME for libsumo")

# One library target per src/ folder (vw::<folder>, tested in tests/<folder>), listed so that each
# comes after the targets it links; folders that do not exist yet are skipped.
foreach(module core world vessel pilot traffic coupling protocols io sensors ais radar direction_finder web scenario sweep score app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()
if(VW_BUILD_CONVERTERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/converters/CMakeLists.txt)
  add_subdirectory(converters)
endif()
add_subdirectory(sumo_net)
add_subdirectory(scenarios)

if(VW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

cmake_minimum_required(VERSION 3.25)
project(demcheck VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# No -ffast-math: results must be bit-identical run to run and follow IEEE arithmetic.
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# solver/: the DEM solver library. Knows nothing of scenario files, references or reports.
file(GLOB SOLVER_SOURCES CONFIGURE_DEPENDS solver/src/*.cpp)
add_library(demcheck_solver STATIC ${SOLVER_SOURCES})
target_include_directories(demcheck_solver PUBLIC solver/include)
target_link_libraries(demcheck_solver PUBLIC Eigen3::Eigen)

# references/analytic/: the closed forms of SPEC section 7.
file(GLOB ANALYTIC_SOURCES CONFIGURE_DEPENDS references/analytic/src/*.cpp)
add_library(demcheck_analytic STATIC ${ANALYTIC_SOURCES})
target_include_directories(demcheck_analytic PUBLIC references/analytic/include harness/include)
target_link_libraries(demcheck_analytic PUBLIC Eigen3::Eigen demcheck_solver)

# harness/: scenario parsing, runners, observables, comparison, divergence table.
file(GLOB HARNESS_SOURCES CONFIGURE_DEPENDS harness/src/*.cpp)
list(FILTER HARNESS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(demcheck_harness STATIC ${HARNESS_SOURCES})
target_include_directories(demcheck_harness PUBLIC harness/include)
target_link_libraries(demcheck_harness PUBLIC demcheck_solver demcheck_analytic
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
target_compile_definitions(demcheck_harness PUBLIC
  DEMCHECK_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/harness/scenarios")

add_executable(demcheck harness/src/main.cpp)
target_link_libraries(demcheck PRIVATE demcheck_harness CLI11::CLI11)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(demcheck_tests ${TEST_SOURCES})
  target_link_libraries(demcheck_tests PRIVATE demcheck_harness GTest::gtest GTest::gtest_main)
  target_compile_definitions(demcheck_tests PRIVATE
    DEMCHECK_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
    DEMCHECK_CLI="$<TARGET_FILE:demcheck>")
  add_dependencies(demcheck_tests demcheck)
  include(GoogleTest)
  gtest_discover_tests(demcheck_tests DISCOVERY_TIMEOUT 60)
endif()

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
find_package(OpenMP REQUIRED)   # Debian's libgomp: the many-body force loop
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)   # btScalar = double

# core/: the vocabulary (plain data: vectors, model names, materials) every layer shares.
add_library(demcheck_vocabulary INTERFACE)
target_include_directories(demcheck_vocabulary INTERFACE core/include)
target_link_libraries(demcheck_vocabulary INTERFACE Eigen3::Eigen)

# solver/: the DEM solver library. Knows nothing of scenario files, references or reports.
file(GLOB SOLVER_SOURCES CONFIGURE_DEPENDS solver/src/*.cpp)
add_library(demcheck_solver STATIC ${SOLVER_SOURCES})
target_include_directories(demcheck_solver PUBLIC solver/include)
target_link_libraries(demcheck_solver PUBLIC demcheck_vocabulary OpenMP::OpenMP_CXX)
# sqrt without the errno branch, so that a repeated sqrt of one overlap is computed once: the
# values are the same IEEE results (errno is never read).
target_compile_options(demcheck_solver PUBLIC -fno-math-errno)
# No fused multiply-add: a*b + c rounds twice wherever it is computed, so the pair pass gives the
# same bits on every instruction set it dispatches to (lanes.h) and as the two-body path.
target_compile_options(demcheck_solver PUBLIC -ffp-contract=off)
# The pair pass once per instruction set, picked at run time (ParticleSystem, available_lanes()).
set_source_files_properties(solver/src/pair_pass_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
set_source_files_properties(solver/src/pair_pass_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma")  # Eigen requires FMA beside AVX-512; no contraction (above)

# core/: the value types every code and the harness share (the scenario value, trajectories,
# divergence rows, the seam a reference code plugs into) and the plumbing every code uses (atomic
# file writes, subprocesses with a timeout). It does not depend on the solver.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS core/src/*.cpp)
add_library(demcheck_core STATIC ${CORE_SOURCES})
target_link_libraries(demcheck_core PUBLIC demcheck_vocabulary fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(demcheck_core PUBLIC -ffp-contract=off -fno-math-errno)  # as the solver: the same arithmetic everywhere

# references/<code>/: one library per code; each knows its own code only, and none knows the solver
# (cmake/check_independence.cmake, run on every build before any reference compiles; and below, at
# configure time, the references' link libraries).
add_custom_target(demcheck_independence_check
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_independence.cmake
  COMMENT "Checking that references/ uses neither the solver nor the harness")
set(DEMCHECK_REFERENCES "")
function(demcheck_reference name)
  file(GLOB sources CONFIGURE_DEPENDS references/${name}/src/*.cpp)
  if(sources)
    add_library(demcheck_${name} STATIC ${sources})
    target_include_directories(demcheck_${name} PUBLIC references/${name}/include)
    target_link_libraries(demcheck_${name} PUBLIC demcheck_core ${ARGN})
    add_dependencies(demcheck_${name} demcheck_independence_check)
  else()  # a code whose adapter has no sources yet
    add_library(demcheck_${name} INTERFACE)
    target_include_directories(demcheck_${name} INTERFACE references/${name}/include)
    target_link_libraries(demcheck_${name} INTERFACE demcheck_core ${ARGN})
  endif()
  foreach(library IN ITEMS ${ARGN})
    if(library MATCHES "^demcheck_(solver|harness)$")
      message(FATAL_ERROR "references/${name} links ${library}: a reference code must not use the solver or the harness")
    endif()
  endforeach()
  set(DEMCHECK_REFERENCES ${DEMCHECK_REFERENCES} demcheck_${name} PARENT_SCOPE)
endfunction()
demcheck_reference(parameterisation)
demcheck_reference(analytic demcheck_parameterisation)
demcheck_reference(lammps demcheck_parameterisation)
demcheck_reference(yade)
demcheck_reference(bullet demcheck_parameterisation PkgConfig::BULLET)
demcheck_reference(chrono)

# harness/: scenario parsing, runners, observables, comparison, divergence table; harness/kinds/: one
# folder per test kind (its observables, closed forms, kept trajectories, pictures) and their registry.
file(GLOB HARNESS_SOURCES CONFIGURE_DEPENDS harness/src/*.cpp)
file(GLOB_RECURSE KIND_SOURCES CONFIGURE_DEPENDS harness/kinds/*.cpp)
list(FILTER HARNESS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(demcheck_harness STATIC ${HARNESS_SOURCES} ${KIND_SOURCES})
target_include_directories(demcheck_harness PUBLIC harness/include)
# The kinds use the observable helpers of harness/src and their shared picture helpers.
target_include_directories(demcheck_harness PRIVATE harness/src harness/kinds)
target_link_libraries(demcheck_harness PUBLIC demcheck_core demcheck_solver demcheck_analytic demcheck_lammps
  demcheck_yade demcheck_bullet demcheck_chrono tomlplusplus::tomlplusplus Threads::Threads
  SQLite::SQLite3)
target_compile_definitions(demcheck_harness PUBLIC
  DEMCHECK_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/harness/scenarios"
  DEMCHECK_CHRONO_DATA="${CMAKE_CURRENT_SOURCE_DIR}/references/chrono/data"
  DEMCHECK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(demcheck_harness PUBLIC DEMCHECK_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/reports/plot.py")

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

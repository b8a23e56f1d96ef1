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
# Every folder of references/ is a code (or a module the codes share, like parameterisation): its
# optional reference.cmake finds what it needs and lists its extra link libraries in
# DEMCHECK_REFERENCE_LINKS. Adding a code needs no line here.
file(GLOB reference_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/references/*)
list(SORT reference_folders)
foreach(folder IN LISTS reference_folders)
  if(IS_DIRECTORY ${folder}/include OR IS_DIRECTORY ${folder}/src)
    get_filename_component(reference_name ${folder} NAME)
    set(DEMCHECK_REFERENCE_LINKS "")
    include(${folder}/reference.cmake OPTIONAL)
    demcheck_reference(${reference_name} ${DEMCHECK_REFERENCE_LINKS})
  endif()
endforeach()

# harness/kinds/<kind>/predict.cpp: each test kind's closed forms. They are a reference too, so they
# are built apart from the harness, with the core and the parameterisation only (no solver include
# path), and cmake/check_independence.cmake holds them as it holds references/.
file(GLOB KIND_PREDICT_SOURCES CONFIGURE_DEPENDS harness/kinds/*/predict.cpp)
add_library(demcheck_closed_forms STATIC ${KIND_PREDICT_SOURCES})
target_include_directories(demcheck_closed_forms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} harness/kinds)
target_link_libraries(demcheck_closed_forms PUBLIC demcheck_core demcheck_analytic)
add_dependencies(demcheck_closed_forms demcheck_independence_check)

# harness/: one folder per stage, each declaration beside its definition, included as
# "harness/<stage>/<file>.h": scenario (the file to the Scenario value, the data folder), run (the
# solver runner, the code registry, the matrix), observe, compare (the only place that compares),
# report, history (the SQLite history, the nightly sweeps, the mutation score), cli (the commands);
# kinds/ holds one folder per test kind (observables, kept trajectories, pictures, the registry).
file(GLOB HARNESS_SOURCES CONFIGURE_DEPENDS harness/scenario/*.cpp harness/run/*.cpp harness/observe/*.cpp
     harness/compare/*.cpp harness/report/*.cpp harness/history/*.cpp harness/cli/*.cpp)
file(GLOB_RECURSE KIND_SOURCES CONFIGURE_DEPENDS harness/kinds/*.cpp)
list(FILTER KIND_SOURCES EXCLUDE REGEX ".*/predict\\.cpp$")
list(FILTER HARNESS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(demcheck_harness STATIC ${HARNESS_SOURCES} ${KIND_SOURCES})
target_include_directories(demcheck_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The kinds' own headers and their shared picture helpers.
target_include_directories(demcheck_harness PRIVATE harness/kinds)
target_link_libraries(demcheck_harness PUBLIC demcheck_core demcheck_solver demcheck_closed_forms
  ${DEMCHECK_REFERENCES} tomlplusplus::tomlplusplus Threads::Threads SQLite::SQLite3)
# No source path is compiled in: the scenarios, Chrono's recorded data and reports/plot.py are found
# at run time (harness/scenario/data_dir.h): $DEMCHECK_DATA_DIR, else
# <bin>/../share/demcheck (the install below), else the source tree above the executable.
add_executable(demcheck harness/cli/main.cpp)
target_link_libraries(demcheck PRIVATE demcheck_harness CLI11::CLI11)

# `cmake --install build --prefix P`: P/bin/demcheck and, in the source tree's layout that the
# run-time lookup expects at <bin>/../share/demcheck, the files it reads.
install(TARGETS demcheck RUNTIME DESTINATION bin)
install(DIRECTORY harness/scenarios DESTINATION share/demcheck/harness)
install(DIRECTORY references/chrono/data DESTINATION share/demcheck/references/chrono)
install(FILES reports/plot.py DESTINATION share/demcheck/reports)

# tests/support: the builders the tests share (rows, scenario texts, cases, glass beads, scratch
# folders), header only; tools/measure uses some of them too.
add_library(demcheck_test_support INTERFACE)
target_include_directories(demcheck_test_support INTERFACE tests)

# Hand measurements of the reference codes (tools/measure/README.md), built only when asked for.
foreach(measure IN ITEMS lammps_scenarios lammps_bench yade_scenarios)
  add_executable(demcheck_measure_${measure} EXCLUDE_FROM_ALL tools/measure/${measure}.cpp)
  target_link_libraries(demcheck_measure_${measure} PRIVATE demcheck_harness demcheck_test_support)
endforeach()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Two executables, labelled for ctest: `integration` runs a program outside the build (lmp, yade,
  # mpirun, python3 with matplotlib) or the demcheck command line; `unit` is everything else (in
  # process; /bin/sh scripts may stand in for the reference programs). `ctest -L unit` needs only
  # the build's packages.
  set(DEMCHECK_INTEGRATION_TEST_SOURCES
    tests/harness/cli_test.cpp
    tests/harness/nightly_cli_test.cpp
    tests/harness/report_plots_test.cpp
    tests/references/lammps_bench_run_test.cpp
    tests/references/lammps_run_test.cpp
    tests/references/yade_run_test.cpp)
  file(GLOB_RECURSE DEMCHECK_UNIT_TEST_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} tests/*.cpp)
  list(REMOVE_ITEM DEMCHECK_UNIT_TEST_SOURCES ${DEMCHECK_INTEGRATION_TEST_SOURCES})
  foreach(kind IN ITEMS unit integration)
    string(TOUPPER ${kind} KIND)
    add_executable(demcheck_${kind}_tests ${DEMCHECK_${KIND}_TEST_SOURCES})
    target_link_libraries(demcheck_${kind}_tests PRIVATE demcheck_harness demcheck_test_support GTest::gtest
      GTest::gtest_main)
    # The tests run from the build tree and are never installed: unlike the demcheck executable they
    # find the source tree's files through this absolute path (tests/support/paths.h).
    target_compile_definitions(demcheck_${kind}_tests PRIVATE
      DEMCHECK_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
    gtest_discover_tests(demcheck_${kind}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${kind})
  endforeach()
  target_compile_definitions(demcheck_integration_tests PRIVATE DEMCHECK_CLI="$<TARGET_FILE:demcheck>")
  add_dependencies(demcheck_integration_tests demcheck)

  # The mutation check (tools/mutation-check): rebuilds and verifies the tree once per planted
  # defect, far too long for `make test`. Label `mutation`; disabled unless DEMCHECK_MUTATION_TESTS
  # is ON, then `ctest -L mutation` runs it (`make test` excludes the label in any case).
  option(DEMCHECK_MUTATION_TESTS "let ctest run the mutation check (ctest -L mutation)" OFF)
  if(EXISTS ${CMAKE_SOURCE_DIR}/tools/mutation-check)
    add_test(NAME MutationCheck
      COMMAND ${CMAKE_SOURCE_DIR}/tools/mutation-check --out ${CMAKE_BINARY_DIR}/mutation
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(MutationCheck PROPERTIES LABELS mutation TIMEOUT 86400)
    if(NOT DEMCHECK_MUTATION_TESTS)
      set_tests_properties(MutationCheck PROPERTIES DISABLED TRUE)
    endif()
  endif()
endif()

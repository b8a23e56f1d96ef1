# Driver that runs Project Chrono's SMC contact code (ChSystemSMC and ChSystemMulticoreSMC) on the
# seven two-body validation tests of Sunday et al. (2020) and writes the CSV files kept in
# ../data/. A standalone project: configure it against an installed (or built) Chrono with
#   cmake -S . -B build -DChrono_DIR=<chrono install>/lib/cmake/Chrono
# It is not part of demcheck's own build.
cmake_minimum_required(VERSION 3.18)
project(chrono_smc_driver CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Chrono COMPONENTS Multicore CONFIG REQUIRED)

add_executable(chrono_smc_driver
  src/main.cpp
  src/common.cpp
  src/test2_cohesion.cpp
  src/test3_normal_impact.cpp
  src/test4_oblique_impact.cpp
  src/test5_sliding.cpp
  src/test6_rolling.cpp
  src/test7_spinning.cpp)
target_include_directories(chrono_smc_driver PRIVATE src)
target_link_libraries(chrono_smc_driver PRIVATE ${CHRONO_TARGETS})

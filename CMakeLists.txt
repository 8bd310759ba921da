cmake_minimum_required(VERSION 3.25)
project(gaitdds
  VERSION 0.1.0
  DESCRIPTION "Gait phase, stair slope and locomotion mode from one shank IMU, as DDS microservices"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITDDS_BUILD_TESTS "Build the test suite" ON)
option(GAITDDS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GAITDDS_BUILD_EXAMPLES "Build examples/ (a user's own subscriber; the suite runs it)" ON)
option(GAITDDS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAITDDS_NATIVE_ARCH "Compile for this machine's CPU (-march=native): AVX2/AVX-512 for the networks" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(GaitddsWarnings)
include(GaitddsSanitizers)
include(GaitddsArch)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)

add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(offline)
find_package(OpenSSL REQUIRED)  # MCU link MACs, DDS Security file checks
add_subdirectory(mcu_link)
find_package(CLI11 REQUIRED)
add_subdirectory(services)
add_subdirectory(tools)
if(GAITDDS_BUILD_EXAMPLES)
  add_subdirectory(examples/gait_listener)
endif()

if(GAITDDS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAITDDS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(GaitddsPackage)

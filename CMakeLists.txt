cmake_minimum_required(VERSION 3.25)
project(seedtwin VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the physics is slow in Debug and the benchmarks assume optimisation.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEEDTWIN_BUILD_TESTS "Build the GoogleTest suites under tests/ and register them with ctest" ON)
option(SEEDTWIN_BUILD_SLOW_TESTS
  "Build the test executables whose tests all carry the ctest label slow or long" ON)
option(SEEDTWIN_BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" ON)
option(SEEDTWIN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/SeedtwinDependencies.cmake)
include(cmake/SeedtwinCompileOptions.cmake)

add_subdirectory(seeds)
add_subdirectory(soil)
add_subdirectory(machines)
add_subdirectory(twin)

if(SEEDTWIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEEDTWIN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

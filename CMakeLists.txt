# locosim — top-level build.
cmake_minimum_required(VERSION 3.18)
project(locosim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian's Simbody is built without NDEBUG and some of its class layouts depend on it:
# code that includes Simbody headers under -DNDEBUG crashes. Keep NDEBUG out of every
# configuration (tests/core/simbody_ndebug_test.cpp guards this).
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()

option(LOCOSIM_BUILD_TESTS "Build the unit and scenario tests" ON)
option(LOCOSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(src)
if(LOCOSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LOCOSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

cmake_minimum_required(VERSION 3.25)
project(ehl_bearing
  VERSION 0.1.0
  DESCRIPTION "EHL contact tables and lubricated ball-bearing dynamics (Wijnant, Wensing, van Nijen 1999)"
  LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ProjectOptions)
include(Dependencies)
include(ProjectTesting)
include(GitVersion)

add_subdirectory(common)
add_subdirectory(ehl_tables)
add_subdirectory(bearing_sim)
add_subdirectory(bench)

if(EHLB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

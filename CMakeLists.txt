# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(LocoStudio VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Modular-robot locomotion studio")

option(LOCO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOCO_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(LOCO_BUILD_TESTS "Build the test suite" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_AUTOMOC ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/LocoFlags.cmake)
include(cmake/LocoDependencies.cmake)

add_subdirectory(core)
if(NOT LOCO_FUZZ)
  add_subdirectory(widgets)
  add_subdirectory(app)
  include(cmake/LocoInstall.cmake)
endif()
if(LOCO_BUILD_TESTS OR LOCO_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

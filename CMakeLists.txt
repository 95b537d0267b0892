cmake_minimum_required(VERSION 3.16)
project(Articulate VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Forward and inverse kinematics for robots and characters")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(ARTICULATE_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ARTICULATE_TOP_LEVEL ON)
endif()
option(ARTICULATE_BUILD_TESTS "Build the GoogleTest suite" ${ARTICULATE_TOP_LEVEL})
option(ARTICULATE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${ARTICULATE_TOP_LEVEL})
option(ARTICULATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(ARTICULATE_TOP_LEVEL AND NOT EMSCRIPTEN)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

add_subdirectory(core)

if(ARTICULATE_BUILD_TESTS AND NOT EMSCRIPTEN)
  enable_testing()
  add_subdirectory(native-tests)
endif()
if(ARTICULATE_BUILD_BENCHMARKS AND NOT EMSCRIPTEN)
  add_subdirectory(bench)
endif()
if(EMSCRIPTEN)
  add_subdirectory(bindings)
endif()

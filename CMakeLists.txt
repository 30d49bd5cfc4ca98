cmake_minimum_required(VERSION 3.22)
project(poinsot VERSION 0.1.0 LANGUAGES C CXX)

# poinsot: exact-geometry toolkit for grasp and fixture analysis and synthesis.
# Four libraries, dependencies pointing one way:
#   geometry  <-  closure  <-  synthesis
#   geometry  <-  closure  <-  io
#   apps (the `poinsot` executable) links all of them.
# Every target asks for C++20 itself (target_compile_features); no GNU extensions.

set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(POINSOT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POINSOT_FUZZ "Build the libFuzzer targets of the readers (clang; scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PoinsotDependencies)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)  # GCC 12 false positives in std::string concatenation
endif()

add_subdirectory(geometry)
add_subdirectory(closure)
add_subdirectory(synthesis)
add_subdirectory(io)
add_subdirectory(apps)
if(POINSOT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(POINSOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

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
option(POINSOT_BUILD_PYTHON "Build the poinsot Python module (pybind11, python/)" ON)
option(POINSOT_FUZZ "Build the libFuzzer targets of the readers (clang; scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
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

# The installed package: `cmake --install build/release --prefix PREFIX` puts the libraries,
# their headers, the `poinsot` executable and lib/cmake/poinsot/ (config, version, targets,
# the GLPK/dxflib finder) under PREFIX; consumers `find_package(poinsot 0.1)`.
include(CMakePackageConfigHelpers)
set(poinsot_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/poinsot)
install(EXPORT poinsotTargets NAMESPACE poinsot:: DESTINATION ${poinsot_config_dir})
configure_package_config_file(cmake/poinsotConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/poinsotConfig.cmake
  INSTALL_DESTINATION ${poinsot_config_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/poinsotConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/poinsotConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/poinsotConfigVersion.cmake
  cmake/PoinsotSystemLibraries.cmake DESTINATION ${poinsot_config_dir})

if(POINSOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# after enable_testing(): python/ adds the pytest suite to ctest
if(POINSOT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Every dependency comes from a Debian 12 package (scripts/install-deps.sh); nothing is
# downloaded at configure or build time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(simdjson 3 REQUIRED)  # the fast JSON Lines reader (io/src/grasp_json_fast.cpp)
find_package(CLI11 REQUIRED)
find_package(Qhull REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)  # Debian libtinyxml2-dev: SVG outlines (io/src/outline_svg.cpp)
# Debian libfcl-dev 0.7 (with libccd and octomap, which its config file finds): exact distance
# queries for the hand's links (synthesis/src/hand_fcl.cpp), the target `fcl`.
find_package(fcl 0.7 REQUIRED)
if(POINSOT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# GLPK and dxflib ship no CMake package: imported targets GLPK::GLPK and dxflib::dxflib made
# from their headers and libraries by cmake/PoinsotSystemLibraries.cmake, which is installed
# beside poinsotConfig.cmake so that the installed package recreates them the same way.
include(${CMAKE_CURRENT_LIST_DIR}/PoinsotSystemLibraries.cmake)
find_package(Threads REQUIRED)  # synthesis runs std::thread workers beside TBB

# poinsot_add_library(NAME PUBLIC_DEPS ... PRIVATE_DEPS ...): one library per top-level
# folder, sources globbed from src/, public headers in include/poinsot/<name>/, C++20 for
# the library and whoever links it. Each library is installed with its headers and exported
# as poinsot::NAME (cmake/poinsotConfig.cmake.in).
function(poinsot_add_library name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT sources)
    message(FATAL_ERROR "library ${name} has no sources in src/")
  endif()
  add_library(poinsot_${name} STATIC ${sources})
  add_library(poinsot::${name} ALIAS poinsot_${name})
  target_include_directories(poinsot_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(poinsot_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_features(poinsot_${name} PUBLIC cxx_std_20)
  # position-independent code: the Python module (python/) links these static libraries into
  # a shared object
  set_target_properties(poinsot_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  install(TARGETS poinsot_${name} EXPORT poinsotTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

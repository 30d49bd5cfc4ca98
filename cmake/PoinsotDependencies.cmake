# Every dependency comes from a Debian 12 package (scripts/install-deps.sh); nothing is
# downloaded at configure or build time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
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

# GLPK ships no CMake package: an imported target from its header and library.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(poinsot_glpk INTERFACE)
target_include_directories(poinsot_glpk SYSTEM INTERFACE ${GLPK_INCLUDE_DIR})
target_link_libraries(poinsot_glpk INTERFACE ${GLPK_LIBRARY})
add_library(GLPK::GLPK ALIAS poinsot_glpk)

# dxflib ships no CMake package either.
find_path(DXFLIB_INCLUDE_DIR dl_dxf.h PATH_SUFFIXES dxflib REQUIRED)
find_library(DXFLIB_LIBRARY dxflib REQUIRED)
add_library(poinsot_dxflib INTERFACE)
target_include_directories(poinsot_dxflib SYSTEM INTERFACE ${DXFLIB_INCLUDE_DIR})
target_link_libraries(poinsot_dxflib INTERFACE ${DXFLIB_LIBRARY})
add_library(dxflib::dxflib ALIAS poinsot_dxflib)

# poinsot_add_library(NAME PUBLIC_DEPS ... PRIVATE_DEPS ...): one library per top-level
# folder, sources globbed from src/, public headers in include/poinsot/<name>/, C++20 for
# the library and whoever links it.
function(poinsot_add_library name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT sources)
    message(FATAL_ERROR "library ${name} has no sources in src/")
  endif()
  add_library(poinsot_${name} STATIC ${sources})
  add_library(poinsot::${name} ALIAS poinsot_${name})
  target_include_directories(poinsot_${name}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(poinsot_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_features(poinsot_${name} PUBLIC cxx_std_20)
endfunction()

# Imported targets for the two dependencies that ship no CMake package (Debian libglpk-dev,
# libdxflib-dev), made from their header and library. Used by the build
# (cmake/PoinsotDependencies.cmake) and installed beside poinsotConfig.cmake, whose exported
# static libraries link them privately ($<LINK_ONLY:GLPK::GLPK>): a consumer finds them the
# same way. Does nothing for a target that already exists.
if(NOT TARGET GLPK::GLPK)
  find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
  find_library(GLPK_LIBRARY glpk REQUIRED)
  add_library(GLPK::GLPK INTERFACE IMPORTED)
  set_target_properties(GLPK::GLPK PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${GLPK_LIBRARY}")
endif()

if(NOT TARGET dxflib::dxflib)
  find_path(DXFLIB_INCLUDE_DIR dl_dxf.h PATH_SUFFIXES dxflib REQUIRED)
  find_library(DXFLIB_LIBRARY dxflib REQUIRED)
  add_library(dxflib::dxflib INTERFACE IMPORTED)
  set_target_properties(dxflib::dxflib PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${DXFLIB_INCLUDE_DIR}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${DXFLIB_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${DXFLIB_LIBRARY}")
endif()

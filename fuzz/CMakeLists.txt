# libFuzzer targets for the readers of untrusted files (issue 11): grasp JSON and JSON Lines,
# DXF and SVG outlines, meshes through assimp and the direct binary STL reader.
# Configured only with -DPOINSOT_FUZZ=ON and clang (scripts/fuzz.sh does both, in its own
# build directory). To keep the build short, the targets do not link the project's libraries:
# one static library compiles, with the sanitizers, only the reader sources of io and the
# geometry sources they call (the linker reports any missing one).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "POINSOT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# -O1 and line tables only: what libFuzzer's documentation suggests, and quicker to build than
# -O2 -g (scripts/fuzz.sh configures the build type "Fuzz", which adds no flags of its own).
set(poinsot_fuzz_flags -O1 -gline-tables-only -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(reader_sources
  io/src/grasp_json.cpp io/src/grasp_json_fast.cpp io/src/json_reading.cpp
  io/src/outline.cpp io/src/outline_chain.cpp io/src/outline_dxf.cpp io/src/outline_svg.cpp
  io/src/mesh_load.cpp io/src/mesh_text_check.cpp
  geometry/src/contact.cpp geometry/src/curve_boundary.cpp geometry/src/friction_cone.cpp
  geometry/src/grasp.cpp geometry/src/mesh.cpp geometry/src/mesh_repair.cpp
  geometry/src/mesh_repair_self_intersection.cpp geometry/src/number_text.cpp
  geometry/src/planar_boundary.cpp geometry/src/polygon.cpp geometry/src/polygon_boundary.cpp)
list(TRANSFORM reader_sources PREPEND ${PROJECT_SOURCE_DIR}/)
add_library(poinsot_fuzz_readers STATIC ${reader_sources})
target_include_directories(poinsot_fuzz_readers PUBLIC
  ${PROJECT_SOURCE_DIR}/geometry/include ${PROJECT_SOURCE_DIR}/closure/include ${PROJECT_SOURCE_DIR}/io/include
  PRIVATE ${PROJECT_SOURCE_DIR}/io/src ${PROJECT_SOURCE_DIR}/geometry/src)
target_link_libraries(poinsot_fuzz_readers
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json simdjson::simdjson dxflib::dxflib assimp::assimp tinyxml2::tinyxml2)
target_compile_features(poinsot_fuzz_readers PUBLIC cxx_std_20)
target_compile_options(poinsot_fuzz_readers PRIVATE ${poinsot_fuzz_flags})

# fuzz_NAME from NAME_fuzz.cpp
foreach(name grasp_json outline_dxf outline_svg mesh_assimp mesh_binary_stl)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE poinsot_fuzz_readers)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE ${poinsot_fuzz_flags})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
add_custom_target(fuzz_targets DEPENDS fuzz_grasp_json fuzz_outline_dxf fuzz_outline_svg fuzz_mesh_assimp fuzz_mesh_binary_stl)

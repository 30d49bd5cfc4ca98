# io reads problems and writes answers: it depends on geometry (the problem types) and on
# closure (the Verdict it serialises and the Geometric_result it draws); closure does not
# depend on io, so dependencies still point one way.
# assimp reads meshes (io/src/mesh_load.cpp), tinyxml2 SVG outlines, dxflib DXF outlines.
poinsot_add_library(io
  PUBLIC_DEPS poinsot::closure poinsot::geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json dxflib::dxflib assimp::assimp tinyxml2::tinyxml2)

# The built-in hands (data/hands/*.json) are embedded into io at build time: a generated
# source in the build tree holds their texts (cmake/EmbedTextFiles.cmake), regenerated when a
# hand file changes, so that `builtin_hand("barrett")` works from any directory.
file(GLOB builtin_hand_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/hands/*.json)
list(SORT builtin_hand_files)
string(REPLACE ";" "|" builtin_hand_inputs "${builtin_hand_files}")
set(builtin_hand_source ${CMAKE_CURRENT_BINARY_DIR}/builtin_hand_files.cpp)
add_custom_command(
  OUTPUT ${builtin_hand_source}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${builtin_hand_source} "-DINPUTS=${builtin_hand_inputs}"
          -DHEADER=builtin_hand_files.h -DFUNCTION=builtin_hand_files
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTextFiles.cmake
  DEPENDS ${builtin_hand_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedTextFiles.cmake
  COMMENT "Embedding the built-in hands (data/hands/*.json)"
  VERBATIM)
target_sources(poinsot_io PRIVATE ${builtin_hand_source})

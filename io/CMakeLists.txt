# io reads problems and writes answers: it depends on geometry (the problem types) and on
# closure (the Verdict it serialises and the Geometric_result it draws); closure does not
# depend on io, so dependencies still point one way.
# assimp reads meshes (io/src/mesh_load.cpp), tinyxml2 SVG outlines, dxflib DXF outlines,
# simdjson JSON Lines grasp problems (io/src/grasp_json_fast.cpp; nlohmann for the rest).
poinsot_add_library(io
  PUBLIC_DEPS poinsot::closure poinsot::geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json simdjson::simdjson dxflib::dxflib assimp::assimp tinyxml2::tinyxml2)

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

# The HTML viewer (io/html_viewer.h) embeds three.js r111 from Debian's libjs-three (read here
# at build time from the install, never copied into the repository; the binary needs no file
# at run time) and the viewer's own script and style (io/src/viewer/). Without libjs-three
# the build still succeeds and `--html` is refused with a message naming the package.
set(POINSOT_THREE_JS_DIR /usr/share/javascript/three CACHE PATH "three.js r111 (Debian libjs-three), embedded in --html pages")
set(POINSOT_THREE_JS_LICENCE /usr/share/doc/libjs-three/copyright CACHE FILEPATH "three.js's licence notice, kept in --html pages")
set(viewer_inputs ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer/viewer_errors.js ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer/viewer_script.js ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer/viewer_style.css)
set(three_js_inputs ${POINSOT_THREE_JS_DIR}/three.min.js ${POINSOT_THREE_JS_DIR}/examples/js/loaders/GLTFLoader.js
    ${POINSOT_THREE_JS_DIR}/examples/js/controls/OrbitControls.js ${POINSOT_THREE_JS_LICENCE})
set(three_js_found TRUE)
foreach(input IN LISTS three_js_inputs)
  if(NOT EXISTS ${input})
    set(three_js_found FALSE)
  endif()
endforeach()
if(three_js_found)
  list(APPEND viewer_inputs ${three_js_inputs})
else()
  message(WARNING "three.js (Debian libjs-three) not found in ${POINSOT_THREE_JS_DIR}: --html pages are disabled")
endif()
string(REPLACE ";" "|" viewer_input_list "${viewer_inputs}")
set(viewer_source ${CMAKE_CURRENT_BINARY_DIR}/viewer_files.cpp)
add_custom_command(
  OUTPUT ${viewer_source}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${viewer_source} "-DINPUTS=${viewer_input_list}"
          -DHEADER=viewer_files.h -DFUNCTION=viewer_files
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTextFiles.cmake
  DEPENDS ${viewer_inputs} ${PROJECT_SOURCE_DIR}/cmake/EmbedTextFiles.cmake
  COMMENT "Embedding the HTML viewer's files (three.js, io/src/viewer/)"
  VERBATIM)
target_sources(poinsot_io PRIVATE ${viewer_source})

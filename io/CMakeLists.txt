# io reads problems and writes answers: it depends on geometry (the problem types) and on
# closure (the Verdict it serialises and the Geometric_result it draws); closure does not
# depend on io, so dependencies still point one way.
# assimp reads meshes (io/src/mesh_load.cpp), tinyxml2 SVG outlines, dxflib DXF outlines.
poinsot_add_library(io
  PUBLIC_DEPS poinsot::closure poinsot::geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json dxflib::dxflib assimp::assimp tinyxml2::tinyxml2)

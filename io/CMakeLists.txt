# io reads problems and writes answers: it depends on geometry (the problem types) and on
# closure (the Verdict it serialises and the Geometric_result it draws); closure does not
# depend on io, so dependencies still point one way.
# tinyxml2 (Debian libtinyxml2-dev) parses SVG outlines (io/src/outline_svg.cpp).
find_package(tinyxml2 REQUIRED)
poinsot_add_library(io
  PUBLIC_DEPS poinsot::closure poinsot::geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json dxflib::dxflib assimp::assimp tinyxml2::tinyxml2)

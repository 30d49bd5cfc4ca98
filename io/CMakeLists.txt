poinsot_add_library(io
  PUBLIC_DEPS poinsot::geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json dxflib::dxflib assimp::assimp CGAL::CGAL)

poinsot_add_library(closure
  PUBLIC_DEPS poinsot::geometry
  PRIVATE_DEPS CGAL::CGAL GLPK::GLPK Qhull::qhull_r)

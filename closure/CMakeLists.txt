poinsot_add_library(closure
  PUBLIC_DEPS poinsot::geometry
  PRIVATE_DEPS CGAL::CGAL Boost::headers GLPK::GLPK Qhull::qhull_r TBB::tbb)

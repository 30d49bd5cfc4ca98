poinsot_add_library(geometry
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS CGAL::CGAL embree)

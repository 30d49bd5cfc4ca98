#pragma once
/// \file spatial_hull.h (private)
/// The Ferrari-Canny measures with Qhull (SPEC 3, 7), as GraspIt computes them: the convex
/// hull of points in R^d, the smallest `-offset` over its facets (the radius of the largest
/// origin-centred ball inside, negative when the origin is outside) and the hull volume.

#include <Eigen/Core>

#include <string>

namespace poinsot::detail {

struct Qhull_ball {
  bool ok = false;           ///< Qhull built the hull (false: `error` says why)
  std::string error;         ///< Qhull's first error line when it failed
  double r_ball = 0.0;       ///< min over facets of -offset (facet planes `n.x + offset = 0`, unit outward `n`)
  double volume = 0.0;       ///< hull volume
  Eigen::VectorXd worst_normal;  ///< unit outward normal of the facet nearest the origin
};

/// computes the hull of the columns of `points` (d x N) with Qhull (reentrant C API,
/// "Qt"). Floating point. Never throws on a degenerate set: a flat set gives `ok = false`.
Qhull_ball qhull_ball(const Eigen::MatrixXd& points);

}  // namespace poinsot::detail

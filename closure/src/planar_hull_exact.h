#pragma once
/// \file planar_hull_exact.h (private)
/// The exact convex-hull decision of planar force closure (SPEC 1, 3), shared by
/// `check_hull` and by the LP variant (which needs it for frictionless grasps and to tell a
/// marginal grasp from one not in equilibrium).

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/grasp.h>

#include <vector>

namespace poinsot::detail {

/// The exact answer: where the origin of wrench space lies relative to the convex hull of the
/// exact primitive wrenches (see planar_exact_wrenches.h).
struct Exact_hull_decision {
  Closure closure = Closure::not_in_equilibrium;
  /// affine dimension of the wrench set: 0 (all equal), 1 (collinear), 2 (coplanar) or 3.
  int dimension = 0;
  /// when not FC: a unit normal `n` (grasp units: torque about `o` not divided by r_max)
  /// with `n^T w <= 0` for every primitive wrench `w` (`< 0` when not in equilibrium), so
  /// that `-n` is an external wrench the grasp cannot resist. Computed in floating point from
  /// the exact supporting plane. Zero when FC.
  Eigen::Vector3d separating_normal = Eigen::Vector3d::Zero();
  /// when FC: the cone edges (indices in `cone_edges` order over all contacts) whose wrenches
  /// are vertices of the hull; they positively span R^3.
  std::vector<int> vertex_edges;
};

/// decides, exactly on the input doubles, whether the origin is strictly inside the hull
/// (force closure), in it but not in its interior (marginal: on a facet, or the hull is flat
/// and contains it) or outside (not in equilibrium). A certified interval filter settles the
/// common case; `use_filter = false` skips it and always builds the exact CGAL hull (the
/// reference the filter is tested against). \pre the contacts are valid.
Exact_hull_decision decide_planar_hull(const Grasp_2& grasp, bool use_filter = true);

}  // namespace poinsot::detail

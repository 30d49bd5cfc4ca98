#pragma once
/// \file planar_exact_wrenches.h (private)
/// The planar primitive wrenches as exact CGAL objects built from the input doubles, for the
/// exact decisions of the planar baselines (SPEC 1, 2). A cone edge is the unnormalised
/// expression `z + mu perp(z)` or `z - mu perp(z)` (`z` alone when `mu = 0`), in the order of
/// `cone_edges`; its wrench is `(v, (c - o) x v)` with the torque about `o`, NOT divided by
/// `r_max` and with `v` not normalised: each wrench is a positive multiple of the one
/// `primitive_wrenches` returns (after scaling the torque axis by `r_max`), so positive spans,
/// equilibrium and every sign decided on them are those of the grasp itself. Epeck numbers are
/// lazy: intervals first, exact rationals only when a sign is uncertain.

#include "exact_numbers.h"

#include <poinsot/geometry/grasp.h>

#include <vector>

namespace poinsot::detail {

using Exact_number = Exact_kernel::FT;

/// An exact planar cone edge: the contact it belongs to and its direction.
struct Exact_cone_edge {
  int contact = 0;
  Exact_number x, y;
};

/// returns the exact cone edges of every contact, in contact order (two per frictional
/// contact, one per frictionless one), matching `cone_edges` / `primitive_wrenches` columns.
std::vector<Exact_cone_edge> exact_cone_edges(const Grasp_2& grasp);

/// returns the exact sign of the moment `(c - about) x v` of the edge `edge` of the contact at
/// `point` about the point `about`.
CGAL::Sign exact_moment_sign(const Vector2& point, const Exact_cone_edge& edge, const Vector2& about);

/// returns the exact wrenches `(vx, vy, (c - o) x v)` of the edges (see the file comment).
std::vector<Exact_kernel::Point_3> exact_wrench_points(const Grasp_2& grasp, const std::vector<Exact_cone_edge>& edges);

}  // namespace poinsot::detail

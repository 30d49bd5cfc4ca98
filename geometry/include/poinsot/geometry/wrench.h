#pragma once
/// \file wrench.h
/// Primitive contact wrenches (SPEC 1): `w_ij = (v_ij, (c_i - o) x v_ij / r_max)`.

#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/grasp.h>

namespace poinsot {

/// returns the planar primitive wrenches as columns `(fx, fy, tz)`, one per cone edge in
/// contact order, with unit cone edges and the torque divided by `r_max`. Floating point.
Wrenches_2 primitive_wrenches(const Grasp_2& grasp);

/// returns the spatial primitive wrenches `(f, t)` (edges as `cone_edges`, `v . zhat = 1`,
/// torque divided by `r_max`), `m` per frictional contact, 1 per frictionless one.
Wrenches_3 primitive_wrenches(const Grasp_3& grasp, const Cone_options_3& options);

}  // namespace poinsot

#pragma once
/// \file wrench.h
/// Primitive contact wrenches (SPEC 1, 9): `w_ij = (v_ij, (c_i - o) x v_ij / r_max)`, and the
/// torsional wrenches of soft contacts.

#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/grasp.h>

#include <vector>

namespace poinsot {

/// returns the planar primitive wrenches as columns `(fx, fy, tz)`, one per cone edge in
/// contact order, with unit cone edges and the torque divided by `r_max`. Floating point.
Wrenches_2 primitive_wrenches(const Grasp_2& grasp);

/// One primitive wrench of a spatial grasp, kept as the doubles that define it. About a
/// reference point `p` its force is `force` and its torque `(point - p) x force + pitch force`
/// (a screw of pitch `pitch` through `point`):
/// * a friction-pyramid edge `v_ij` (`cone_edges`, `v . zhat = 1`): pitch 0;
/// * a frictionless contact's single edge: `force = zhat`, pitch 0;
/// * a soft contact's two torsional wrenches (SPEC 9, `|tau_n| <= gamma f_n`):
///   `force = zhat`, pitch `+gamma` and `-gamma`.
/// `direction` is the same wrench's force as exact data, the one the exact verdicts are
/// decided on: `force` itself for a pyramid edge, and the input normal scaled by a power of
/// two (exact; not normalised) for the other two kinds, so that structural degeneracies -- forces through one
/// line, coplanar frictionless normals -- stay exact whatever the rounding of `zhat`. The
/// exact wrench of `direction` is a positive multiple of the wrench of `force` up to that
/// rounding.
struct Primitive_wrench_3 {
  int contact = 0;  ///< index of the contact in the grasp
  Vector3 point = Vector3::Zero();
  Vector3 force = Vector3::UnitZ();
  Vector3 direction = Vector3::UnitZ();
  double pitch = 0.0;
};

/// returns the primitive wrenches of the grasp in contact order: the `m` pyramid edges of a
/// frictional contact (one edge when `mu = 0`), then, for a soft contact, its two torsional
/// wrenches. \pre the contacts are valid (`validate_contact`).
std::vector<Primitive_wrench_3> primitive_wrench_sources(const Grasp_3& grasp, const Cone_options_3& options);

/// fills `sources` (cleared first) with the same wrenches, reusing its capacity: a caller that
/// keeps the vector between grasps allocates nothing once it has grown (a checker's hot loop).
void primitive_wrench_sources(const Grasp_3& grasp, const Cone_options_3& options,
                              std::vector<Primitive_wrench_3>& sources);

/// returns the spatial primitive wrenches `(f, t)` of `primitive_wrench_sources` as columns
/// about `o` with the torque divided by `r_max`. Floating point.
Wrenches_3 primitive_wrenches(const Grasp_3& grasp, const Cone_options_3& options);

}  // namespace poinsot

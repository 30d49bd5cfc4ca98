#pragma once
/// \file spatial_exact.h (private)
/// Exact combinatorial decisions of the spatial tests (SPEC 3, 9) on the doubles that define
/// the primitive wrenches (`Primitive_wrench_3`): rank of a few torques, signs of their triple
/// products, collinearity of contact points, and positive spanning of R^3 by torques (exact
/// 3D hull). Every result here is exact: a static floating-point filter, then CGAL intervals,
/// then exact rationals.

#include <poinsot/geometry/types.h>
#include <poinsot/geometry/wrench.h>

#include <optional>
#include <span>
#include <vector>

namespace poinsot::detail {

/// The torque of a primitive wrench about a reference point, `(point - reference) x d +
/// pitch d` with `d` the wrench's exact `direction`, kept as its inputs so that signs and ranks
/// are evaluated exactly on them: the torques of one contact about another lie exactly in a
/// plane, which rounded torques do not.
struct Torque_source {
  const Primitive_wrench_3* wrench = nullptr;
  Vector3 reference = Vector3::Zero();
  /// returns the torque in floating point (for measures and hints, not for decisions).
  Vector3 rounded() const;
};

/// returns the rank (0..3) of the exact torques.
int torque_rank(std::span<const Torque_source> torques);

/// returns the sign of det(T_a, T_b, T_c) of the exact torques.
int torque_triple_sign(const Torque_source& a, const Torque_source& b, const Torque_source& c);

/// returns true when all the points lie on one line (or coincide), exactly.
bool all_collinear(std::span<const Vector3> points);

/// Positive spanning of R^3 decided with the exact convex hull of the torques (as points).
struct Torque_hull {
  bool spans = false;            ///< the origin is strictly inside the hull (exact)
  std::optional<double> m_ball;  ///< distance from the origin to the nearest hull facet when it spans (floating point)
  /// when it does not span: a unit vector `u` with `u . T >= 0` for every torque (floating
  /// point, from an exact hull facet or the flat hull's plane), when one was found
  std::optional<Vector3> separating;
};

/// decides whether the exact torques positively span R^3: the origin strictly inside their
/// exact convex hull (CGAL Epeck); `m_ball` (floating point) scales torques by `1 / r_max`.
Torque_hull exact_torque_hull(std::span<const Torque_source> torques, double r_max);

/// returns true when the unit vector `zhat` lies strictly inside the friction pyramid spanned
/// by `edges` (consecutive edges in counterclockwise order about `zhat`, as `cone_edges` gives
/// them): `det(v_j, v_j+1, zhat) > 0` for every pair, exactly.
bool strictly_inside_pyramid(std::span<const Vector3> edges, const Vector3& zhat);

/// returns true when the origin lies strictly inside the convex hull of the four vectors
/// (a tetrahedron), i.e. they positively span R^3, exactly.
bool positively_span_3(const Vector3& a, const Vector3& b, const Vector3& c, const Vector3& d);

}  // namespace poinsot::detail

#pragma once
/// \file spatial_exact.h (private)
/// Exact combinatorial decisions of the spatial tests (SPEC 3), evaluated with CGAL's exact
/// predicates on the given doubles: rank of a few 3-vectors, signs of triple products,
/// collinearity of contact points, positive spanning of R^3 by torques (exact 3D hull), and
/// the exact rank of a wrench matrix.

#include <poinsot/geometry/types.h>

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace poinsot::detail {

/// A torque `(to - from) x edge` (a contact's lever about a reference contact times a cone
/// edge), kept as its inputs so that signs and ranks are evaluated exactly on them: the
/// torques of one contact about another lie exactly in a plane, which rounded torques do not.
struct Torque_source {
  Vector3 from, to, edge;
};

/// returns the rank (0..3) of the exact torques (interval filter, rational fallback).
int torque_rank(std::span<const Torque_source> torques);

/// returns the sign of det(T_a, T_b, T_c) of the exact torques.
int torque_triple_sign(const Torque_source& a, const Torque_source& b, const Torque_source& c);

/// returns the rank (0..3) of the 3-vectors, exactly.
int exact_rank_3(std::span<const Vector3> vectors);

/// returns the sign (-1, 0, 1) of det(a, b, c), exactly.
int triple_product_sign(const Vector3& a, const Vector3& b, const Vector3& c);

/// returns true when all the points lie on one line (or coincide), exactly.
bool all_collinear(std::span<const Vector3> points);

/// Positive spanning of R^3 decided with the exact convex hull of the vectors (as points).
struct Torque_hull {
  bool spans = false;            ///< the origin is strictly inside the hull (exact)
  std::optional<double> m_ball;  ///< distance from the origin to the nearest hull facet when it spans (floating point)
};

/// decides whether the vectors positively span R^3: the origin strictly inside their convex
/// hull, with CGAL's exact predicates. A flat (coplanar) set never spans.
Torque_hull torque_hull(std::span<const Vector3> vectors);

/// decides whether the exact torques positively span R^3: the origin strictly inside their
/// exact convex hull (CGAL Epeck); `m_ball` (floating point) scales torques by `1 / r_max`.
Torque_hull exact_torque_hull(std::span<const Torque_source> torques, double r_max);

/// returns the rank of the matrix, exactly (rational Gaussian elimination on the doubles).
int exact_rank(const Eigen::MatrixXd& matrix);

}  // namespace poinsot::detail

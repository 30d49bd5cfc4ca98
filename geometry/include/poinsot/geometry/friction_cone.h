#pragma once
/// \file friction_cone.h
/// Linearised Coulomb friction cones (SPEC 1, thesis eq. 2.3).

#include <poinsot/geometry/contact.h>

#include <array>
#include <cmath>
#include <vector>

namespace poinsot {

/// The edges of a planar friction cone: `z + mu perp(z)` and `z - mu perp(z)` (z rotated by
/// +alpha, then -alpha, alpha = atan(mu)), or the single edge `z` when `mu = 0`. The edges
/// are not normalised: they keep the length of `z`, so that they are the exact expressions
/// the exact predicates are evaluated on.
struct Cone_edges_2 {
  std::array<Vector2, 2> edges;
  int count = 0;
};

/// returns the two (or one, for `mu = 0`) unnormalised cone edges of a planar contact.
/// (Inline: the planar tests' hot loops call it per contact.)
inline Cone_edges_2 cone_edges(const Contact_2& contact) {
  const Vector2& z = contact.normal;
  if (contact.mu == 0.0) return {{z, Vector2::Zero()}, 1};
  return {{z + contact.mu * perp(z), z - contact.mu * perp(z)}, 2};
}

/// returns the planar cone edges as unit vectors (what measures such as `Q_G` use).
inline Cone_edges_2 unit_cone_edges(const Contact_2& contact) {
  const Vector2& z = contact.normal;
  const double mu = contact.mu;
  const double inverse_length = 1.0 / std::sqrt(z.squaredNorm() * (1.0 + mu * mu));  // |z +- mu perp(z)|
  if (mu == 0.0) return {{inverse_length * z, Vector2::Zero()}, 1};
  return {{inverse_length * (z + mu * perp(z)), inverse_length * (z - mu * perp(z))}, 2};
}

/// Options of the inscribed friction pyramid in 3D (SPEC 1).
struct Cone_options_3 {
  int edges = 12;      ///< number of pyramid edges `m` (>= 3)
  double phase = 0.0;  ///< rotation of the pyramid about the normal, radians
};

/// returns the tangent frame `(t1, t2)` of a unit normal `zhat`: `t1 = normalize(e x zhat)`
/// with `e` the coordinate axis least aligned with `zhat` (first of x, y, z on ties),
/// `t2 = zhat x t1` (SPEC 1).
std::array<Vector3, 2> tangent_frame(const Vector3& unit_normal);

/// returns the `m` pyramid edges `v_j = zhat + mu (cos(2 pi j/m + phase) t1 + sin(...) t2)`,
/// so that `v_j . zhat = 1` (SPEC 1); a single edge `zhat` when `mu = 0`.
/// \pre the contact is valid (`validate_contact`).
std::vector<Vector3> cone_edges(const Contact_3& contact, const Cone_options_3& options);

}  // namespace poinsot

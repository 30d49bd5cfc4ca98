#pragma once
/// \file friction_cone.h
/// Linearised Coulomb friction cones (SPEC 1, thesis eq. 2.3).

#include <poinsot/geometry/contact.h>

#include <array>
#include <cmath>
#include <vector>

namespace poinsot {

/// The edges of a planar friction cone in number type `NT`: their coordinates `{x, y}`, the
/// second edge unused (zero) when `count` is 1.
template <class NT>
struct Planar_cone_edges {
  std::array<std::array<NT, 2>, 2> edges;
  int count = 0;
};

/// returns the edges of a planar contact's friction cone (SPEC 1), `z + mu perp(z)` then
/// `z - mu perp(z)` (z rotated by +alpha, then -alpha, alpha = atan(mu)), or the single edge
/// `z` when `mu = 0`, unnormalised (they keep the length of `z`), evaluated in `NT` from the
/// input doubles as the one expression every planar method uses: `(zx - mu zy, zy + mu zx)`
/// and `(zx + mu zy, zy - mu zx)`, each product `mu z` computed once. So they are exact for an
/// exact `NT` (CGAL::Mpzf, Epeck's FT: exact predicates evaluate on them), enclosures for CGAL
/// intervals, and the same rounded doubles everywhere for `double` (one rounding per
/// operation, which the static filters' error bounds assume). `NT` must be constructible from
/// `double` and have `+`, `-`, `*`. (Inline: the planar tests' hot loops call it per contact.)
template <class NT>
Planar_cone_edges<NT> cone_edges(const Contact_2& contact) {
  const NT zx(contact.normal.x()), zy(contact.normal.y());
  if (contact.mu == 0.0) return {{{{zx, zy}, {NT(0.0), NT(0.0)}}}, 1};
  const NT mu(contact.mu);
  const NT mu_zx = mu * zx, mu_zy = mu * zy;
  return {{{{zx - mu_zy, zy + mu_zx}, {zx + mu_zy, zy - mu_zx}}}, 2};
}

/// The edges of a planar friction cone as vectors (`cone_edges<double>`): the second is zero
/// when `count` is 1.
struct Cone_edges_2 {
  std::array<Vector2, 2> edges;
  int count = 0;
};

/// returns the two (or one, for `mu = 0`) unnormalised cone edges of a planar contact:
/// `cone_edges<double>` as vectors (the same doubles).
inline Cone_edges_2 cone_edges(const Contact_2& contact) {
  const Planar_cone_edges<double> cone = cone_edges<double>(contact);
  return {{Vector2(cone.edges[0][0], cone.edges[0][1]), Vector2(cone.edges[1][0], cone.edges[1][1])}, cone.count};
}

/// returns the planar cone edges as unit vectors (what measures such as `Q_G` use): those of
/// `cone_edges` times one rounded 1 / |z +- mu perp(z)| per contact (one square root).
inline Cone_edges_2 unit_cone_edges(const Contact_2& contact) {
  const Vector2& z = contact.normal;
  const double mu = contact.mu;
  const double inverse_length = 1.0 / std::sqrt(z.squaredNorm() * (1.0 + mu * mu));  // |z +- mu perp(z)|
  Cone_edges_2 cone = cone_edges(contact);
  for (int side = 0; side < cone.count; ++side) cone.edges[side] *= inverse_length;
  return cone;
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

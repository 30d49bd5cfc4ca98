#pragma once
/// \file friction_cone.h
/// Linearised Coulomb friction cones (SPEC 1, thesis eq. 2.3).

#include <poinsot/geometry/contact.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

namespace poinsot {

/// The edges of a planar friction cone in number type `NT`: their coordinates `{x, y}`, the
/// second edge unused (zero) when `count` is 1.
template <class NT>
struct Planar_cone_edges {
  std::array<std::array<NT, 2>, 2> edges;
  int count = 0;
};

/// The powers of two by which the planar cone-edge constructions scale a contact, exactly, so
/// that no edge coordinate, moment or squared length overflows or underflows for any finite
/// non-zero normal (5e-324 to 1.8e308 long) and any finite `mu` (issue 11). Both are zero for
/// the grasps of practice (largest normal coordinate in [2^-40, 2^40], `mu <= 2^40`): then
/// nothing is scaled. Otherwise the normal is taken times `2^normal_exponent`, which brings its
/// largest coordinate into [1/4, 1/2); and when `mu > 2^40` both terms of `z +- mu perp(z)` are
/// taken times `2^-mu_exponent` besides, which brings `mu` into [1, 2). Each edge is then a
/// positive multiple of the unscaled one: the same direction, so the same verdicts (SPEC 1:
/// verdicts use only the normals' directions).
struct Planar_cone_scale {
  int normal_exponent = 0;
  int mu_exponent = 0;
};

namespace detail {

/// returns the scaling of an extreme contact (see `planar_cone_scale`).
inline Planar_cone_scale extreme_cone_scale(const Contact_2& contact, double largest) {
  const bool big_mu = contact.mu > 0x1p40;
  return {-2 - std::ilogb(largest), big_mu ? std::ilogb(contact.mu) : 0};  // (largest in [2^e, 2^(e+1)), e = ilogb)
}

}  // namespace detail

/// returns the scaling of `contact`'s cone edges (see `Planar_cone_scale`). (Always inlined,
/// as the constructions below: the planar tests' hot loops call them per contact, in
/// translation units large enough for the compiler to stop inlining on its own.)
/// \pre the normal is finite and non-zero and `mu` is finite and non-negative.
[[gnu::always_inline]] inline Planar_cone_scale planar_cone_scale(const Contact_2& contact) {
  const double largest = std::max(std::abs(contact.normal.x()), std::abs(contact.normal.y()));
  if (largest >= 0x1p-40 && largest <= 0x1p40 && contact.mu <= 0x1p40) [[likely]] return {};
  return detail::extreme_cone_scale(contact, largest);
}

namespace detail {

/// returns `x 2^exponent` in NT: exact for exact number types (factors of at most 2^1000,
/// each a double), enclosing for intervals, and for `double` rounded once (`ldexp`: exact
/// unless the result is below 2^-1022, where its absolute error is at most 2^-1075).
template <class NT>
NT times_power_of_two(double x, int exponent) {
  if constexpr (std::is_same_v<NT, double>) {
    return std::ldexp(x, exponent);
  } else {
    NT result(x);
    while (exponent != 0) {
      const int step = std::clamp(exponent, -1000, 1000);
      result = result * NT(std::ldexp(1.0, step));
      exponent -= step;
    }
    return result;
  }
}

}  // namespace detail

namespace detail {

/// returns the edges `(ax - mu zy, ay + mu zx)` and `(ax + mu zy, ay - mu zx)` in NT: the one
/// expression of the cone edges, with `(ax, ay) = (zx, zy)` unless `mu` is scaled.
template <class NT>
[[gnu::always_inline]] inline Planar_cone_edges<NT> edges_of(const NT& ax, const NT& ay, const NT& zx, const NT& zy,
                                                             const NT& mu) {
  const NT mu_zx = mu * zx, mu_zy = mu * zy;
  return {{{{ax - mu_zy, ay + mu_zx}, {ax + mu_zy, ay - mu_zx}}}, 2};
}

/// returns the cone edges of an extreme contact, scaled as `scale` says (see `cone_edges`).
template <class NT>
Planar_cone_edges<NT> scaled_cone_edges(const Contact_2& contact, const Planar_cone_scale& scale) {
  const int k = scale.normal_exponent, m = scale.mu_exponent;
  const double x = contact.normal.x(), y = contact.normal.y();
  const NT zx = times_power_of_two<NT>(x, k), zy = times_power_of_two<NT>(y, k);
  if (contact.mu == 0.0) return {{{{zx, zy}, {NT(0.0), NT(0.0)}}}, 1};
  if (m == 0) return edges_of<NT>(zx, zy, zx, zy, NT(contact.mu));
  // mu in [1, 2) (exact), and the z term scaled alike
  return edges_of<NT>(times_power_of_two<NT>(x, k - m), times_power_of_two<NT>(y, k - m), zx, zy,
                      NT(std::ldexp(contact.mu, -m)));
}

}  // namespace detail

/// returns the edges of a planar contact's friction cone (SPEC 1), `z + mu perp(z)` then
/// `z - mu perp(z)` (z rotated by +alpha, then -alpha, alpha = atan(mu)), or the single edge
/// `z` when `mu = 0`, unnormalised, evaluated in `NT` from the input doubles as the one
/// expression every planar method uses: `(zx - mu zy, zy + mu zx)` and `(zx + mu zy, zy -
/// mu zx)`, each product `mu z` computed once. For the grasps of practice they keep the length
/// of `z`; extreme normals and friction are first scaled by powers of two
/// (`planar_cone_scale`), exactly in exact types, so that the edges stay in the doubles'
/// range: `z` by `2^k` (k the normal exponent) and, for `mu > 2^40`, the `z` term and `mu` by
/// `2^-m` besides (m the mu exponent). So the edges are exact positive multiples of `z +- mu
/// perp(z)` for an exact `NT` (CGAL::Mpzf, Epeck's FT: exact predicates evaluate on them),
/// enclosures of them for CGAL intervals (under upward rounding), and the same rounded doubles
/// everywhere for `double` (one rounding per operation, which the static filters' error bounds
/// assume; a scaled coordinate below 2^-1022 of an extreme normal or `mu` rounds by at most
/// 2^-1075, which those bounds also cover). `NT` must be constructible from `double` and have
/// `+`, `-`, `*`. (Always inlined but for the scaling: the planar tests' hot loops call it per
/// contact.)
template <class NT>
[[gnu::always_inline]] inline Planar_cone_edges<NT> cone_edges(const Contact_2& contact, const Planar_cone_scale& scale) {
  if (scale.normal_exponent != 0 || scale.mu_exponent != 0) [[unlikely]] return detail::scaled_cone_edges<NT>(contact, scale);
  const NT zx(contact.normal.x()), zy(contact.normal.y());
  if (contact.mu == 0.0) return {{{{zx, zy}, {NT(0.0), NT(0.0)}}}, 1};
  return detail::edges_of<NT>(zx, zy, zx, zy, NT(contact.mu));
}

/// returns `cone_edges<NT>(contact, planar_cone_scale(contact))`.
template <class NT>
[[gnu::always_inline]] inline Planar_cone_edges<NT> cone_edges(const Contact_2& contact) {
  return cone_edges<NT>(contact, planar_cone_scale(contact));
}

/// The edges of a planar friction cone as vectors (`cone_edges<double>`): the second is zero
/// when `count` is 1.
struct Cone_edges_2 {
  std::array<Vector2, 2> edges;
  int count = 0;
};

/// returns the two (or one, for `mu = 0`) unnormalised cone edges of a planar contact:
/// `cone_edges<double>` as vectors (the same doubles, scaled as `planar_cone_scale` says).
[[gnu::always_inline]] inline Cone_edges_2 cone_edges(const Contact_2& contact, const Planar_cone_scale& scale) {
  const Planar_cone_edges<double> cone = cone_edges<double>(contact, scale);
  return {{Vector2(cone.edges[0][0], cone.edges[0][1]), Vector2(cone.edges[1][0], cone.edges[1][1])}, cone.count};
}
[[gnu::always_inline]] inline Cone_edges_2 cone_edges(const Contact_2& contact) {
  return cone_edges(contact, planar_cone_scale(contact));
}

/// returns the planar cone edges as unit vectors (what measures such as `Q_G` use), for any
/// finite non-zero normal and finite `mu`: `edges` (which must be `cone_edges(contact,
/// scale)`) times one rounded 1 / |z' +- mu perp(z')| per contact (one square root; z' the
/// normal as `scale` scales it, so that the square neither overflows nor underflows, and
/// normals that differ by a power of two give the same doubles), or, for `mu > 2^40`, each
/// edge normalised on its own (Eigen's `stableNormalized`). Floating point.
[[gnu::always_inline]] inline Cone_edges_2 unit_cone_edges(const Contact_2& contact, const Planar_cone_scale& scale,
                                                           Cone_edges_2 edges) {
  if (scale.mu_exponent != 0) [[unlikely]] {
    for (int side = 0; side < edges.count; ++side) edges.edges[side] = edges.edges[side].stableNormalized();
    return edges;
  }
  const int k = scale.normal_exponent;
  const Vector2 z = k == 0 ? contact.normal : Vector2(std::ldexp(contact.normal.x(), k), std::ldexp(contact.normal.y(), k));
  const double mu = contact.mu;
  const double inverse_length = 1.0 / std::sqrt(z.squaredNorm() * (1.0 + mu * mu));  // |z' +- mu perp(z')|
  for (int side = 0; side < edges.count; ++side) edges.edges[side] *= inverse_length;
  return edges;
}

/// returns the planar cone edges of `contact` as unit vectors (see above).
inline Cone_edges_2 unit_cone_edges(const Contact_2& contact) {
  const Planar_cone_scale scale = planar_cone_scale(contact);
  return unit_cone_edges(contact, scale, cone_edges(contact, scale));
}

/// Options of the inscribed friction pyramid in 3D (SPEC 1).
struct Cone_options_3 {
  int edges = 12;      ///< number of pyramid edges `m` (>= 3)
  double phase = 0.0;  ///< rotation of the pyramid about the normal, radians (any finite value: taken modulo 2 pi)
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

#pragma once
// A reference for the planar geometric test (SPEC 2), written the plain way: every force
// through o of every pair of cone edges, with exact numbers (CGAL's exact kernel), and the
// verdict from all of them; Q_G from the exact hull of all their tips. O(n^2) pairs and O(F^2)
// span tests: small grasps only for the verdict, up to 64 contacts for Q_G. Also a generator of
// grasps of every kind the test must handle, generic and degenerate.

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/grasp.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace poinsot::test {

using Exact_kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Exact = Exact_kernel::FT;

/// A cone edge with exact direction v = z +- mu perp(z) and moment t = (c - o) x v, and its
/// floating-point unit direction, rounded direction and |moment| (as the test computes them, so
/// that the tips are the same doubles).
struct Reference_edge {
  Exact vx, vy, t;
  CGAL::Sign sign;
  Vector2 unit, direction;
  double abs_moment;
};

/// The static filter's error bounds on a rounded moment and on a rounded force coordinate,
/// 11 u R V and 37 u R V^2 (planar_geometric.cpp), times 2^20: the test takes a rounded value
/// below them from exact numbers. Infinite where the filter gives way (extreme scales).
struct Inaccurate {
  double moment, force;
};

inline Inaccurate inaccurate_below(const Grasp_2& grasp) {
  double lever = 0.0, direction = 0.0;
  for (const Contact_2& contact : grasp.contacts) {
    const Vector2 r = contact.point - grasp.origin;
    lever = std::max({lever, std::abs(r.x()), std::abs(r.y())});
    const double zx = std::abs(contact.normal.x()), zy = std::abs(contact.normal.y());
    direction = std::max({direction, zx + contact.mu * zy, zy + contact.mu * zx});
  }
  const double rv = lever * direction, margin = 0x1p20 * 1.01 * 0x1p-53;
  if (!(rv > 1e-60 && rv < 1e60 && direction > 1e-30 && direction < 1e30))
    return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  return {11.0 * margin * rv, 37.0 * margin * rv * direction};
}

/// returns the grasp's cone edges in the test's numbering (contact order, +alpha then -alpha).
/// The rounded |moment| is the double evaluation's, or the exact one rounded where the double
/// is inaccurate (as the test does), all scaled by 2^(900 - the largest's exponent) if one is
/// below the doubles' range.
inline std::vector<Reference_edge> reference_edges(const Grasp_2& grasp) {
  const double bound = inaccurate_below(grasp).moment;
  bool below_range = false;
  std::vector<Reference_edge> edges;
  for (const Contact_2& contact : grasp.contacts) {
    const Exact rx = Exact(contact.point.x()) - Exact(grasp.origin.x());
    const Exact ry = Exact(contact.point.y()) - Exact(grasp.origin.y());
    const Exact zx(contact.normal.x()), zy(contact.normal.y()), mu(contact.mu);
    const Cone_edges_2 unit = unit_cone_edges(contact);
    const Vector2 r = contact.point - grasp.origin, z = contact.normal;
    for (int side = 0; side < unit.count; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      const Exact vx = contact.mu == 0.0 ? zx : zx - Exact(sign) * mu * zy;
      const Exact vy = contact.mu == 0.0 ? zy : zy + Exact(sign) * mu * zx;
      const Vector2 v =
          contact.mu == 0.0 ? z : Vector2(z.x() - sign * contact.mu * z.y(), z.y() + sign * contact.mu * z.x());
      const Exact t = rx * vy - ry * vx;
      const double rounded = std::abs(r.x() * v.y() - r.y() * v.x());
      const double moment = rounded > bound ? rounded : CGAL::to_double(CGAL::abs(t));
      below_range |= moment == 0.0 && !CGAL::is_zero(t);
      edges.push_back({vx, vy, t, CGAL::sign(t), unit.edges[side], v, moment});
    }
  }
  if (below_range) {
    double largest = 0.0;
    for (const Reference_edge& e : edges) largest = std::max(largest, e.abs_moment);
    const int shift = 900 - (largest > 0.0 ? std::ilogb(largest) : -1074);
    for (Reference_edge& e : edges)
      e.abs_moment = CGAL::to_double(CGAL::abs(e.t) * Exact(std::ldexp(1.0, shift / 2)) *
                                     Exact(std::ldexp(1.0, shift - shift / 2)));
  }
  return edges;
}

/// A force through o: its exact direction, its source and the thesis's tip (floating point).
struct Reference_force {
  Exact x, y;
  Force_through_origin tip;
};

/// The full enumeration (SPEC 2 Step II).
struct Reference {
  std::vector<Reference_force> forces;  // every force through o (zero ones left out)
  bool positive_moment = false, negative_moment = false, balanced_pair = false;
};

/// returns the thesis's tip of the force of edges a, b along |t_b| v_a + |t_a| v_b (SPEC 2
/// table, case b), rounded or, where that is inaccurate, exact and rounded, as the test does.
inline Vector2 concurrent_tip(const Reference_edge& a, const Reference_edge& b, double inaccurate) {
  Vector2 direction = b.abs_moment * a.direction + a.abs_moment * b.direction;
  if (!(std::abs(direction.x()) > inaccurate || std::abs(direction.y()) > inaccurate)) {
    const Exact ta = CGAL::abs(a.t), tb = CGAL::abs(b.t);
    Exact x = tb * a.vx + ta * b.vx, y = tb * a.vy + ta * b.vy;
    for (int scaled = 0;; ++scaled) {
      direction = Vector2(CGAL::to_double(x), CGAL::to_double(y));
      if (direction.cwiseAbs().maxCoeff() > 0x1p-900 || scaled == 3) break;
      x = x * Exact(0x1p1000);
      y = y * Exact(0x1p1000);
    }
  }
  double square = direction.squaredNorm();
  if (!(square > 1e-280 && square < 1e280)) {
    direction /= direction.cwiseAbs().maxCoeff();
    square = direction.squaredNorm();
  }
  return ((a.unit + b.unit).dot(direction) / square) * direction;
}

/// returns every force through o of the grasp, decided with exact numbers.
inline Reference reference_forces(const Grasp_2& grasp) {
  const std::vector<Reference_edge> edges = reference_edges(grasp);
  const double inaccurate = inaccurate_below(grasp).force;
  Reference result;
  for (const Reference_edge& e : edges) {
    result.positive_moment |= e.sign == CGAL::POSITIVE;
    result.negative_moment |= e.sign == CGAL::NEGATIVE;
  }
  const int n = static_cast<int>(edges.size());
  for (int j = 0; j < n; ++j) {
    const Reference_edge& a = edges[j];
    if (a.sign == CGAL::ZERO)
      result.forces.push_back({a.vx, a.vy, {a.unit, j, -1, Pair_configuration::edge_through_origin}});
    for (int k = j + 1; k < n; ++k) {
      const Reference_edge& b = edges[k];
      const bool parallel = CGAL::is_zero(a.vx * b.vy - a.vy * b.vx);
      const bool same_sense = CGAL::is_positive(a.vx * b.vx + a.vy * b.vy);
      if (a.sign == CGAL::ZERO && b.sign == CGAL::ZERO) {
        if (parallel && same_sense)
          result.forces.push_back({a.vx, a.vy, {a.unit + b.unit, j, k, Pair_configuration::e_collinear_same_sense}});
        continue;
      }
      if (a.sign == CGAL::ZERO || b.sign != -a.sign) continue;
      const Exact ta = CGAL::abs(a.t), tb = CGAL::abs(b.t);
      const Exact fx = tb * a.vx + ta * b.vx, fy = tb * a.vy + ta * b.vy;
      if (CGAL::is_zero(fx) && CGAL::is_zero(fy)) {
        result.balanced_pair = true;
        continue;
      }
      Force_through_origin tip{Vector2::Zero(), j, k, Pair_configuration::b_concurrent_origin_between};
      if (!parallel) {
        tip.force = concurrent_tip(a, b, inaccurate);
      } else if (same_sense) {
        tip.configuration = Pair_configuration::c_parallel_same_sense;
        tip.force = a.unit + b.unit;
      } else {
        tip.configuration = Pair_configuration::d_parallel_opposite_outside;
        tip.force = CGAL::is_positive(fx * a.vx + fy * a.vy) ? a.unit : b.unit;
      }
      result.forces.push_back({fx, fy, tip});
    }
  }
  return result;
}

/// How exact directions sit around the origin (the reference's own O(n^2) test).
enum class Reference_span { positive, boundary, open_half_plane };

/// returns whether directions positively span the plane, lie in a closed but no open
/// half-plane, or in an open one (also for no direction). A set in a closed half-plane is in
/// one whose boundary holds one of them; in an open half-plane, in one whose boundary holds
/// its most clockwise or counterclockwise member and nothing opposite to it.
template <class Directions>
Reference_span reference_span(const Directions& d) {
  if (d.empty()) return Reference_span::open_half_plane;
  bool closed = false;
  for (const auto& f : d)
    for (const int side : {1, -1}) {
      bool all_closed = true, all_open = true;
      for (const auto& g : d) {
        const CGAL::Sign cross = CGAL::sign(f.x * g.y - f.y * g.x);
        const int s = side * static_cast<int>(cross);
        all_closed &= s >= 0;
        all_open &= s > 0 || (s == 0 && CGAL::is_positive(f.x * g.x + f.y * g.y));
      }
      if (all_open) return Reference_span::open_half_plane;
      closed |= all_closed;
    }
  return closed ? Reference_span::boundary : Reference_span::positive;
}

/// returns the exact closure status by the full enumeration (SPEC 2 verdict).
inline Closure reference_closure(const Reference& reference) {
  const Reference_span span = reference_span(reference.forces);
  if (reference.positive_moment && reference.negative_moment && span == Reference_span::positive)
    return Closure::force_closure;
  return reference.balanced_pair || span != Reference_span::open_half_plane ? Closure::marginal
                                                                            : Closure::not_in_equilibrium;
}

/// returns the vertices of the exact convex hull of the tips (counterclockwise).
inline std::vector<Vector2> reference_polygon(const Reference& reference) {
  std::vector<Exact_kernel::Point_2> tips, hull;
  for (const Reference_force& f : reference.forces) tips.emplace_back(f.tip.force.x(), f.tip.force.y());
  CGAL::convex_hull_2(tips.begin(), tips.end(), std::back_inserter(hull));
  std::vector<Vector2> result;
  for (const auto& p : hull) result.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  return result;
}

/// Q_G (w1 = w2 = 1) of the exact hull of the tips, and the hull's doubled area: where that is
/// tiny (a sliver of nearly collinear tips) the centroid, and so Q_G, is ill-conditioned, and
/// a floating-point Q_G may differ in any digit.
struct Reference_quality {
  double q_g, twice_area;
};

/// returns Q_G (w1 = w2 = 1) of the exact hull of the tips.
inline Reference_quality reference_q_g(const Reference& reference) {
  std::vector<Exact_kernel::Point_2> tips, hull;
  for (const Reference_force& f : reference.forces) tips.emplace_back(f.tip.force.x(), f.tip.force.y());
  CGAL::convex_hull_2(tips.begin(), tips.end(), std::back_inserter(hull));
  Exact twice_area = 0, weighted_x = 0, weighted_y = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto &p = hull[i], &q = hull[(i + 1) % hull.size()];
    const Exact w = p.x() * q.y() - p.y() * q.x();
    twice_area += w;
    weighted_x += w * (p.x() + q.x());
    weighted_y += w * (p.y() + q.y());
  }
  if (!(twice_area > 0)) return {0.0, 0.0};
  const double gx = CGAL::to_double(weighted_x / (3 * twice_area)), gy = CGAL::to_double(weighted_y / (3 * twice_area));
  return {CGAL::to_double(twice_area) / 2 / (4 * std::numbers::pi) - (gx * gx + gy * gy), CGAL::to_double(twice_area)};
}

/// expects a computed Q_G to be the reference's, to 1e-12 where that is well conditioned.
#define EXPECT_Q_G_NEAR(computed, reference_quality)                                \
  do {                                                                              \
    const ::poinsot::test::Reference_quality expected_ = (reference_quality);       \
    if (expected_.twice_area > 1e-9) {                                              \
      EXPECT_NEAR((computed), expected_.q_g, 1e-12);                                \
    }                                                                               \
  } while (false)

/// The kinds of grasps of `grasps_of_every_kind`.
enum class Grasp_kind {
  ellipse,    ///< SPEC 5's ellipse, random angles: generic
  grid,       ///< integer points, normals and origin: exact zeros (parallel, collinear, concurrent lines, o on them)
  nudged,     ///< the grid moved by one unit in the last place here and there: nearly zero
  rectangle,  ///< contacts on a 4 x 2 rectangle with axis-aligned normals: parallel faces (fixtures)
  disc,       ///< contacts on the unit circle with inward normals: every line of a frictionless one through o
  scaled,     ///< the ellipse at 1e-170 or 1e150 (where the static filter gives way)
};
constexpr int grasp_kinds = 6;

/// returns `count` seeded grasps, cycling through the kinds, with `low` to `high` contacts,
/// frictionless, with one mu for all (0.364 or 1), or mixed per contact.
inline std::vector<Grasp_2> grasps_of_every_kind(std::uint64_t seed, int count, int low, int high) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), unit(0.0, 1.0);
  std::uniform_int_distribution<int> contacts_of(low, high), small_integer(-3, 3);
  std::vector<Grasp_2> grasps;
  for (int g = 0; g < count; ++g) {
    const auto kind = static_cast<Grasp_kind>(g % grasp_kinds);
    const int n = contacts_of(rng), friction = g / grasp_kinds % 4;
    const auto mu = [&] {
      return friction == 0 ? 0.0 : friction == 1 ? 0.364 : friction == 2 ? 1.0 : (unit(rng) < 0.4 ? 0.0 : unit(rng));
    };
    std::vector<Contact_2> contacts;
    Vector2 origin = Vector2::Zero();
    switch (kind) {
      case Grasp_kind::ellipse:
      case Grasp_kind::scaled: {
        const double scale = kind == Grasp_kind::ellipse ? 1.0 : (g % 2 == 0 ? 1e-170 : 1e150);
        for (int i = 0; i < n; ++i) {
          const double t = angle(rng);
          contacts.push_back({scale * Vector2(2 * std::cos(t), std::sin(t)),
                              -Vector2(std::cos(t), 2 * std::sin(t)).normalized(), mu()});
        }
        break;
      }
      case Grasp_kind::grid:
      case Grasp_kind::nudged: {
        const auto coordinate = [&] {
          const double x = small_integer(rng);
          return kind == Grasp_kind::nudged && rng() % 2 == 0 ? std::nextafter(x, rng() % 2 == 0 ? 10.0 : -10.0) : x;
        };
        for (int i = 0; i < n; ++i) {
          Vector2 normal(small_integer(rng), small_integer(rng));
          if (normal.isZero()) normal = Vector2(1, 0);
          contacts.push_back({Vector2(coordinate(), coordinate()), normal, mu()});
        }
        origin = Vector2(coordinate(), coordinate());
        break;
      }
      case Grasp_kind::rectangle: {
        for (int i = 0; i < n; ++i) {
          double s = 12.0 * unit(rng);
          if (rng() % 3 == 0) s = std::round(s * 4) / 4;  // repeated and symmetric positions
          Contact_2 c;
          if (s < 4)
            c = {{-2 + s, -1}, {0, 1}, 0.0};
          else if ((s -= 4) < 2)
            c = {{2, -1 + s}, {-1, 0}, 0.0};
          else if ((s -= 2) < 4)
            c = {{2 - s, 1}, {0, -1}, 0.0};
          else
            c = {{-2, 1 - (s - 4)}, {1, 0}, 0.0};
          c.mu = mu();
          contacts.push_back(c);
        }
        break;
      }
      case Grasp_kind::disc: {
        for (int i = 0; i < n; ++i) {
          const double t = rng() % 2 == 0 ? angle(rng) : std::numbers::pi / 8 * static_cast<double>(rng() % 16);
          contacts.push_back({{std::cos(t), std::sin(t)}, {-std::cos(t), -std::sin(t)}, mu()});
        }
        break;
      }
    }
    grasps.push_back(make_grasp(std::move(contacts), nullptr, origin, 1.0));
  }
  return grasps;
}

}  // namespace poinsot::test

#include "spatial_exact.h"

#include "exact_wrench.h"

#include "exact_numbers.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace poinsot::detail {
namespace {

using Point = Kernel::Point_3;

Point to_point(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

const Point origin_point{0.0, 0.0, 0.0};

template <class Number>
std::array<Number, 3> exact_torque(const Torque_source& s) {
  return detail::exact_torque<Number>(*s.wrench, s.reference);
}

template <class Number>
Number determinant(const std::array<Number, 3>& a, const std::array<Number, 3>& b, const std::array<Number, 3>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/// The sign of `evaluate<Number>()`: interval arithmetic first, exact rationals when the
/// interval contains zero.
template <class Evaluate>
int filtered_sign(const Evaluate& evaluate) {
  {
    const Protect_rounding upward;
    const Interval interval = evaluate(Interval());
    if (interval.inf() > 0.0) return 1;
    if (interval.sup() < 0.0) return -1;
  }
  return static_cast<int>(CGAL::sign(evaluate(Rational())));
}

// Floating-point torques with a static error bound. With e = point - reference and d the
// direction, each computed lever component has relative error <= u (u = 2^-53, one
// subtraction), each product of the cross product another u, the difference another u, and the
// pitch term `pitch d` and its sum two more: a computed component differs from the exact one by
// at most 4 u (|e| + |pitch|) |d| + O(u^2). The filters below test against 4 times (one torque)
// and 16 times (products of torques) larger multiples of these scales; what they cannot
// certify goes to intervals and then to exact rationals.
constexpr double unit_roundoff = 0x1.0p-53;

struct Rounded_torque {
  Vector3 t;
  double scale;  // (|e| + |pitch|) |d|, bounding every component's magnitude
};

Rounded_torque rounded_with_scale(const Torque_source& s) {
  const Primitive_wrench_3& w = *s.wrench;
  const Vector3 e = w.point - s.reference;
  return {e.cross(w.direction) + w.pitch * w.direction, (e.norm() + std::abs(w.pitch)) * w.direction.norm()};
}

int triple_sign(const Torque_source& a, const Torque_source& b, const Torque_source& c) {
  const Rounded_torque ta = rounded_with_scale(a), tb = rounded_with_scale(b), tc = rounded_with_scale(c);
  const double det = ta.t.dot(tb.t.cross(tc.t));
  // 3 torques with relative error 4 u sqrt(3) each, and the determinant's own rounding.
  const double bound = 64.0 * unit_roundoff * ta.scale * tb.scale * tc.scale;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return filtered_sign([&](auto zero) -> decltype(zero) {
    using Number = decltype(zero);
    return determinant(exact_torque<Number>(a), exact_torque<Number>(b), exact_torque<Number>(c));
  });
}

bool is_zero_torque(const Torque_source& a) {
  const Rounded_torque ta = rounded_with_scale(a);
  if (ta.t.lpNorm<Eigen::Infinity>() > 16.0 * unit_roundoff * ta.scale) return false;
  for (int axis = 0; axis < 3; ++axis)
    if (filtered_sign([&](auto zero) -> decltype(zero) { return exact_torque<decltype(zero)>(a)[axis]; }) != 0) return false;
  return true;
}

bool independent(const Torque_source& a, const Torque_source& b) {
  const Rounded_torque ta = rounded_with_scale(a), tb = rounded_with_scale(b);
  if (ta.t.cross(tb.t).lpNorm<Eigen::Infinity>() > 64.0 * unit_roundoff * ta.scale * tb.scale) return true;
  for (int axis = 0; axis < 3; ++axis) {
    const int sign = filtered_sign([&](auto zero) -> decltype(zero) {
      using Number = decltype(zero);
      const auto ta = exact_torque<Number>(a), tb = exact_torque<Number>(b);
      const int p = (axis + 1) % 3, q = (axis + 2) % 3;
      return ta[p] * tb[q] - ta[q] * tb[p];
    });
    if (sign != 0) return true;
  }
  return false;
}

/// returns a unit `u` with `u . p >= 0` (the torques all equal p).
Vector3 separating_of_point(const Vector3& p) {
  return p.norm() > 0.0 ? Vector3(p.normalized()) : Vector3(Vector3::UnitX());
}

/// returns a unit `u` with `u . x >= 0` for every x on the line p + s d.
Vector3 separating_of_line(const Vector3& p, const Vector3& d) {
  const Vector3 unit = d.normalized();
  const Vector3 off = p - p.dot(unit) * unit;  // the line's point nearest the origin
  if (off.norm() > 0.0) return off.normalized();
  return unit.unitOrthogonal();
}

/// returns whether the origin lies strictly inside the convex hull of `points` (exact in the
/// points' kernel; a hull that is not 3-dimensional never holds it) and, if so, the smallest
/// distance from the origin to a hull face divided by `scale` as `m_ball`.
template <class Point>
Torque_hull origin_in_hull(const std::vector<Point>& points, double scale) {
  Torque_hull result;
  const Point origin(0, 0, 0);
  auto to_vector = [](const Point& p) {
    return Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  if (points.empty()) return result;
  {
    const Point& p = points[0];
    std::size_t q = 1;
    while (q < points.size() && points[q] == p) ++q;
    if (q == points.size()) {
      result.separating = separating_of_point(to_vector(p));
      return result;
    }
    std::size_t r = q + 1;
    while (r < points.size() && CGAL::collinear(p, points[q], points[r])) ++r;
    if (r == points.size()) {
      result.separating = separating_of_line(to_vector(p), to_vector(points[q]) - to_vector(p));
      return result;
    }
    std::size_t s = r + 1;
    while (s < points.size() && CGAL::coplanar(p, points[q], points[r], points[s])) ++s;
    if (s == points.size()) {
      const Vector3 a = to_vector(p), normal = (to_vector(points[q]) - a).cross(to_vector(points[r]) - a).normalized();
      result.separating = normal.dot(a) >= 0.0 ? normal : Vector3(-normal);
      return result;
    }
  }
  CGAL::Surface_mesh<Point> hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  double nearest = std::numeric_limits<double>::infinity();
  for (auto face : hull.faces()) {
    auto h = hull.halfedge(face);
    const Point& p = hull.point(hull.source(h));
    const Point& q = hull.point(hull.target(h));
    const Point& r = hull.point(hull.target(hull.next(h)));
    // Faces are oriented outward (counterclockwise seen from outside): an interior point is
    // on the negative side of every face.
    const Vector3 a = to_vector(p), b = to_vector(q), c = to_vector(r);
    const Vector3 normal = (b - a).cross(c - a);
    if (CGAL::orientation(p, q, r, origin) != CGAL::NEGATIVE) {
      // The origin is on or beyond this outward face: every hull point x has n.x <= n.a <= 0.
      result.separating = Vector3(-normal.normalized());
      return result;
    }
    nearest = std::min(nearest, a.dot(normal) / normal.norm() / scale);
  }
  result.spans = true;
  result.m_ball = nearest;
  return result;
}

}  // namespace

int torque_triple_sign(const Torque_source& a, const Torque_source& b, const Torque_source& c) {
  return triple_sign(a, b, c);
}

int torque_rank(std::span<const Torque_source> torques) {
  // The torques of one contact's edges about another point all lie in the plane normal to the
  // lever: exactly coplanar, so a triple of them has determinant exactly 0, which only exact
  // arithmetic can tell. Trying torques of other contacts first keeps the filters certain.
  auto contact_of = [&](std::size_t i) { return torques[i].wrench->contact; };
  std::size_t first = 0;
  while (first < torques.size() && is_zero_torque(torques[first])) ++first;
  if (first == torques.size()) return 0;
  std::size_t second = torques.size();
  for (int pass = 0; pass < 2 && second == torques.size(); ++pass)
    for (std::size_t i = first + 1; i < torques.size(); ++i)
      if ((pass == 1 || contact_of(i) != contact_of(first)) && independent(torques[first], torques[i])) {
        second = i;
        break;
      }
  if (second == torques.size()) return 1;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < torques.size(); ++i) {
      if (i == first || i == second) continue;
      const bool other_contact = contact_of(i) != contact_of(first) && contact_of(i) != contact_of(second);
      if ((pass == 0) != other_contact) continue;
      if (triple_sign(torques[first], torques[second], torques[i]) != 0) return 3;
    }
  return 2;
}

Torque_hull exact_torque_hull(std::span<const Torque_source> torques, double r_max) {
  using Exact_point = Exact_kernel::Point_3;
  using FT = Exact_kernel::FT;
  std::vector<Exact_point> points;
  for (const Torque_source& source : torques) {
    const auto t = exact_torque<FT>(source);
    points.emplace_back(t[0], t[1], t[2]);
  }
  return origin_in_hull(points, r_max);
}

bool all_collinear(std::span<const Vector3> points) {
  if (points.size() < 3) return true;
  const Point a = to_point(points[0]);
  std::size_t second = 1;
  while (second < points.size() && to_point(points[second]) == a) ++second;
  if (second == points.size()) return true;
  const Point b = to_point(points[second]);
  for (std::size_t i = second + 1; i < points.size(); ++i)
    if (!CGAL::collinear(a, b, to_point(points[i]))) return false;
  return true;
}

Vector3 Torque_source::rounded() const { return rounded_with_scale(*this).t; }

bool strictly_inside_pyramid(std::span<const Vector3> edges, const Vector3& zhat) {
  const std::size_t m = edges.size();
  if (m < 3) return false;
  const Point axis = to_point(zhat);
  for (std::size_t j = 0; j < m; ++j)
    if (CGAL::orientation(origin_point, to_point(edges[j]), to_point(edges[(j + 1) % m]), axis) != CGAL::POSITIVE)
      return false;
  return true;
}

bool positively_span_3(const Vector3& a, const Vector3& b, const Vector3& c, const Vector3& d) {
  const Point p[4] = {to_point(a), to_point(b), to_point(c), to_point(d)};
  const CGAL::Orientation whole = CGAL::orientation(p[0], p[1], p[2], p[3]);
  if (whole == CGAL::COPLANAR) return false;
  // The origin is strictly inside iff replacing any vertex by it keeps the orientation.
  for (int replaced = 0; replaced < 4; ++replaced) {
    Point q[4] = {p[0], p[1], p[2], p[3]};
    q[replaced] = origin_point;
    if (CGAL::orientation(q[0], q[1], q[2], q[3]) != whole) return false;
  }
  return true;
}

}  // namespace poinsot::detail

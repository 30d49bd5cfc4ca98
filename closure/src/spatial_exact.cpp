#include "spatial_exact.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace poinsot::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

Point to_point(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

const Point origin_point{0.0, 0.0, 0.0};

template <class Number>
std::array<Number, 3> exact_torque(const Torque_source& s) {
  const Number e0 = Number(s.to.x()) - Number(s.from.x()), e1 = Number(s.to.y()) - Number(s.from.y()),
               e2 = Number(s.to.z()) - Number(s.from.z());
  const Number v0(s.edge.x()), v1(s.edge.y()), v2(s.edge.z());
  return {e1 * v2 - e2 * v1, e2 * v0 - e0 * v2, e0 * v1 - e1 * v0};
}

template <class Number>
Number determinant(const std::array<Number, 3>& a, const std::array<Number, 3>& b, const std::array<Number, 3>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/// The sign of `evaluate<Number>()`: interval arithmetic first, exact rationals when the
/// interval contains zero.
template <class Evaluate>
int filtered_sign(const Evaluate& evaluate) {
  using Interval = CGAL::Interval_nt<>;
  const Interval interval = evaluate(Interval());
  if (interval.inf() > 0.0) return 1;
  if (interval.sup() < 0.0) return -1;
  return static_cast<int>(CGAL::sign(evaluate(CGAL::Exact_rational())));
}

// Floating-point torques with a static error bound: a computed torque component differs from
// the exact one by at most 4 u |e| |v| (u = 2^-53; one subtraction per lever component, two
// products and a difference), so a sign is certain when the computed value exceeds the bound
// (taken 4 times larger for safety); otherwise the interval filter and rationals decide.
constexpr double unit_roundoff = 0x1.0p-53;

struct Rounded_torque {
  Vector3 t;
  double scale;  // |e| |v|, bounding every component's magnitude
};

Rounded_torque rounded(const Torque_source& s) {
  const Vector3 e = s.to - s.from;
  return {e.cross(s.edge), e.norm() * s.edge.norm()};
}

int triple_sign(const Torque_source& a, const Torque_source& b, const Torque_source& c) {
  const Rounded_torque ta = rounded(a), tb = rounded(b), tc = rounded(c);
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
  const Rounded_torque ta = rounded(a);
  if (ta.t.lpNorm<Eigen::Infinity>() > 16.0 * unit_roundoff * ta.scale) return false;
  for (int axis = 0; axis < 3; ++axis)
    if (filtered_sign([&](auto zero) -> decltype(zero) { return exact_torque<decltype(zero)>(a)[axis]; }) != 0) return false;
  return true;
}

bool independent(const Torque_source& a, const Torque_source& b) {
  const Rounded_torque ta = rounded(a), tb = rounded(b);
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

/// returns whether the origin lies strictly inside the convex hull of `points` (exact in the
/// points' kernel; a hull that is not 3-dimensional never holds it) and, if so, the smallest
/// distance from the origin to a hull face divided by `scale` as `m_ball`.
template <class Point>
Torque_hull origin_in_hull(const std::vector<Point>& points, double scale) {
  Torque_hull result;
  const Point origin(0, 0, 0);
  if (points.size() < 4) return result;
  {
    const Point& p = points[0];
    std::size_t q = 1;
    while (q < points.size() && points[q] == p) ++q;
    if (q == points.size()) return result;
    std::size_t r = q + 1;
    while (r < points.size() && CGAL::collinear(p, points[q], points[r])) ++r;
    if (r == points.size()) return result;
    std::size_t s = r + 1;
    while (s < points.size() && CGAL::coplanar(p, points[q], points[r], points[s])) ++s;
    if (s == points.size()) return result;
  }
  CGAL::Surface_mesh<Point> hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  double nearest = std::numeric_limits<double>::infinity();
  auto to_vector = [](const Point& p) {
    return Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  for (auto face : hull.faces()) {
    auto h = hull.halfedge(face);
    const Point& p = hull.point(hull.source(h));
    const Point& q = hull.point(hull.target(h));
    const Point& r = hull.point(hull.target(hull.next(h)));
    // Faces are oriented outward (counterclockwise seen from outside): an interior point is
    // on the negative side of every face.
    if (CGAL::orientation(p, q, r, origin) != CGAL::NEGATIVE) return result;
    const Vector3 a = to_vector(p), b = to_vector(q), c = to_vector(r);
    const Vector3 normal = (b - a).cross(c - a);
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
  std::size_t first = 0;
  while (first < torques.size() && is_zero_torque(torques[first])) ++first;
  if (first == torques.size()) return 0;
  std::size_t second = first + 1;
  while (second < torques.size() && !independent(torques[first], torques[second])) ++second;
  if (second >= torques.size()) return 1;
  for (std::size_t i = second + 1; i < torques.size(); ++i)
    if (triple_sign(torques[first], torques[second], torques[i]) != 0) return 3;
  return 2;
}

Torque_hull exact_torque_hull(std::span<const Torque_source> torques, double r_max) {
  using Exact_kernel = CGAL::Exact_predicates_exact_constructions_kernel;
  using Exact_point = Exact_kernel::Point_3;
  using FT = Exact_kernel::FT;
  std::vector<Exact_point> points;
  for (const Torque_source& source : torques) {
    const auto t = exact_torque<FT>(source);
    points.emplace_back(t[0], t[1], t[2]);
  }
  return origin_in_hull(points, r_max);
}

int triple_product_sign(const Vector3& a, const Vector3& b, const Vector3& c) {
  return static_cast<int>(CGAL::orientation(origin_point, to_point(a), to_point(b), to_point(c)));
}

int exact_rank_3(std::span<const Vector3> vectors) {
  int first = -1;
  for (std::size_t i = 0; i < vectors.size(); ++i)
    if (!(vectors[i].array() == 0.0).all()) {
      first = static_cast<int>(i);
      break;
    }
  if (first < 0) return 0;
  const Point a = to_point(vectors[first]);
  int second = -1;
  for (std::size_t i = first + 1; i < vectors.size(); ++i)
    if (!CGAL::collinear(origin_point, a, to_point(vectors[i]))) {
      second = static_cast<int>(i);
      break;
    }
  if (second < 0) return 1;
  const Point b = to_point(vectors[second]);
  for (std::size_t i = second + 1; i < vectors.size(); ++i)
    if (CGAL::orientation(origin_point, a, b, to_point(vectors[i])) != CGAL::COPLANAR) return 3;
  return 2;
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

Torque_hull torque_hull(std::span<const Vector3> vectors) {
  std::vector<Point> points;
  points.reserve(vectors.size());
  for (const Vector3& v : vectors) points.push_back(to_point(v));
  return origin_in_hull(points, 1.0);
}

int exact_rank(const Eigen::MatrixXd& matrix) {
  using Rational = CGAL::Exact_rational;
  const int rows = static_cast<int>(matrix.rows()), columns = static_cast<int>(matrix.cols());
  std::vector<std::vector<Rational>> a(rows, std::vector<Rational>(columns));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) a[i][j] = Rational(matrix(i, j));
  int rank = 0;
  for (int j = 0; j < columns && rank < rows; ++j) {
    int pivot = -1;
    for (int i = rank; i < rows; ++i)
      if (!CGAL::is_zero(a[i][j])) {
        pivot = i;
        break;
      }
    if (pivot < 0) continue;
    std::swap(a[pivot], a[rank]);
    for (int i = rank + 1; i < rows; ++i) {
      if (CGAL::is_zero(a[i][j])) continue;
      const Rational factor = a[i][j] / a[rank][j];
      for (int k = j; k < columns; ++k) a[i][k] -= factor * a[rank][k];
    }
    ++rank;
  }
  return rank;
}

}  // namespace poinsot::detail

/// The planar convex-hull test (SPEC 1, 3): the verdict from the exact CGAL hull of the exact
/// primitive wrenches in R^3 (flat wrench sets handled explicitly), the Ferrari-Canny
/// measures from floating-point hulls of the unit-edge, r_max-scaled wrenches.

#include "planar_exact_wrenches.h"
#include "planar_grasp_validation.h"
#include "planar_hull_exact.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/wrench.h>

#include "exact_numbers.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace poinsot {
namespace detail {
namespace {

using Exact_point = Exact_kernel::Point_3;
using Exact_vector = Exact_kernel::Vector_3;

Eigen::Vector3d to_eigen(const Exact_vector& v) {
  return {CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())};
}

Eigen::Vector3d unit(const Eigen::Vector3d& v) {
  const double length = v.norm();
  return length > 0.0 ? Eigen::Vector3d(v / length) : v;
}

/// The affine dimension of a point set and the indices of affinely independent points
/// spanning it, found with exact predicates.
template <class Point>
std::pair<int, std::array<std::size_t, 4>> affine_frame(const std::vector<Point>& points) {
  std::array<std::size_t, 4> frame{0, 0, 0, 0};
  const std::size_t count = points.size();
  std::size_t i = 1;
  while (i < count && points[i] == points[0]) ++i;
  if (i >= count) return {0, frame};
  frame[1] = i;
  i = 1;
  while (i < count && CGAL::collinear(points[0], points[frame[1]], points[i])) ++i;
  if (i >= count) return {1, frame};
  frame[2] = i;
  i = 1;
  while (i < count && CGAL::coplanar(points[0], points[frame[1]], points[frame[2]], points[i])) ++i;
  if (i >= count) return {2, frame};
  frame[3] = i;
  return {3, frame};
}

/// The flat cases: every wrench lies in a plane (dimension 2).
void decide_coplanar(const std::vector<Exact_point>& points, const std::array<std::size_t, 4>& frame,
                     Exact_hull_decision& decision) {
  const Exact_point origin(CGAL::ORIGIN);
  const Exact_point &p0 = points[frame[0]], &p1 = points[frame[1]], &p2 = points[frame[2]];
  const Exact_vector normal = CGAL::cross_product(p1 - p0, p2 - p0);
  const CGAL::Orientation side = CGAL::orientation(p0, p1, p2, origin);  // sign of -normal . p0
  if (side != CGAL::ZERO) {
    // Every wrench w has normal . w = normal . p0, whose sign is -side.
    decision.closure = Closure::not_in_equilibrium;
    decision.separating_normal = unit(side == CGAL::POSITIVE ? to_eigen(normal) : Eigen::Vector3d(-to_eigen(normal)));
    return;
  }
  // The plane passes through the origin: decide in a coordinate plane onto which the
  // projection is one-to-one (drop an axis along which the normal has a non-zero component).
  int dropped = 0;
  double largest = -1.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (CGAL::sign(normal[axis]) == CGAL::ZERO) continue;
    const double magnitude = std::abs(CGAL::to_double(normal[axis]));
    if (magnitude > largest) largest = magnitude, dropped = axis;
  }
  const int first = dropped == 0 ? 1 : 0, second = dropped == 2 ? 1 : 2;
  std::vector<Exact_kernel::Point_2> projected, hull;
  projected.reserve(points.size());
  for (const Exact_point& p : points) projected.emplace_back(p[first], p[second]);
  CGAL::convex_hull_2(projected.begin(), projected.end(), std::back_inserter(hull));
  const Exact_kernel::Point_2 origin_2(CGAL::ORIGIN);
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto &a = hull[i], &b = hull[(i + 1) % hull.size()];
    if (CGAL::orientation(a, b, origin_2) == CGAL::RIGHT_TURN) {
      // Outward normal of the counter-clockwise edge (a, b) in the projection, lifted with a
      // zero component along the dropped axis: n . w = n2 . proj(w) < 0 for every wrench.
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[first] = CGAL::to_double(b.y() - a.y());
      n[second] = CGAL::to_double(a.x() - b.x());
      decision.closure = Closure::not_in_equilibrium;
      decision.separating_normal = unit(n);
      return;
    }
  }
  decision.closure = Closure::marginal;  // in the flat hull: both normals of the plane are unresisted
  decision.separating_normal = unit(to_eigen(normal));
}

/// The flat cases: every wrench lies on a line (dimension 1).
void decide_collinear(const std::vector<Exact_point>& points, const std::array<std::size_t, 4>& frame,
                      Exact_hull_decision& decision) {
  const Exact_point origin(CGAL::ORIGIN);
  const Exact_point &p0 = points[frame[0]], &p1 = points[frame[1]];
  const Exact_vector a = p0 - origin, direction = p1 - p0;
  if (!CGAL::collinear(p0, p1, origin)) {
    // The component of p0 orthogonal to the line has the same positive product with every w.
    const Exact_vector orthogonal = a - ((a * direction) / (direction * direction)) * direction;
    decision.closure = Closure::not_in_equilibrium;
    decision.separating_normal = unit(-to_eigen(orthogonal));
    return;
  }
  bool opposite = false;
  for (const Exact_point& p : points) opposite = opposite || CGAL::sign((p - origin) * a) == CGAL::NEGATIVE;
  if (!opposite) {
    decision.closure = Closure::not_in_equilibrium;  // all on one ray from the origin
    decision.separating_normal = unit(-to_eigen(a));
    return;
  }
  decision.closure = Closure::marginal;  // opposite wrenches on one line: any orthogonal normal
  const Eigen::Vector3d along = to_eigen(a);
  Eigen::Index least = 0;
  along.cwiseAbs().minCoeff(&least);
  decision.separating_normal = unit(along.cross(Eigen::Vector3d::Unit(least)));
}

void decide_full(const std::vector<Exact_point>& points, const std::array<std::size_t, 4>& frame,
                 Exact_hull_decision& decision) {
  CGAL::Surface_mesh<Exact_point> mesh;
  CGAL::convex_hull_3(points.begin(), points.end(), mesh);
  const Exact_point origin(CGAL::ORIGIN);
  const Exact_point inside = CGAL::centroid(points[frame[0]], points[frame[1]], points[frame[2]], points[frame[3]]);
  bool on_boundary = false;
  for (const auto face : mesh.faces()) {
    const auto h = mesh.halfedge(face);
    const Exact_point& a = mesh.point(mesh.target(h));
    const Exact_point& b = mesh.point(mesh.target(mesh.next(h)));
    const Exact_point& c = mesh.point(mesh.target(mesh.next(mesh.next(h))));
    const CGAL::Orientation inner = CGAL::orientation(a, b, c, inside);  // never zero: strictly inside
    const CGAL::Orientation side = CGAL::orientation(a, b, c, origin);
    if (side == inner) continue;
    // The outward normal: opposite to the side of the interior point.
    const Eigen::Vector3d normal = to_eigen(CGAL::cross_product(b - a, c - a));
    const Eigen::Vector3d outward = unit(inner == CGAL::POSITIVE ? Eigen::Vector3d(-normal) : normal);
    if (side == CGAL::ZERO) {
      if (!on_boundary) decision.separating_normal = outward;
      on_boundary = true;
      continue;
    }
    decision.closure = Closure::not_in_equilibrium;
    decision.separating_normal = outward;
    return;
  }
  if (on_boundary) {
    decision.closure = Closure::marginal;
    return;
  }
  decision.closure = Closure::force_closure;
  decision.separating_normal.setZero();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const auto vertex : mesh.vertices())
      if (mesh.point(vertex) == points[i]) {
        decision.vertex_edges.push_back(static_cast<int>(i));
        break;
      }
}

/// A floating-point hull of the measures: volume and the signed distance from the origin to
/// the nearest facet plane (positive when the origin is inside).
struct Float_hull {
  int dimension = 0;
  double volume = 0.0;
  double distance = std::numeric_limits<double>::quiet_NaN();  ///< NaN when the set is flat
  std::vector<Eigen::Vector3d> vertices;
};

Float_hull float_hull(const std::vector<Eigen::Vector3d>& input, bool keep_vertices) {
  using Point = detail::Kernel::Point_3;
  std::vector<Point> points;
  points.reserve(input.size());
  for (const Eigen::Vector3d& p : input) points.emplace_back(p.x(), p.y(), p.z());
  Float_hull result;
  result.dimension = affine_frame(points).first;
  if (result.dimension < 3) {
    if (keep_vertices) result.vertices = input;
    return result;
  }
  CGAL::Surface_mesh<Point> mesh;
  CGAL::convex_hull_3(points.begin(), points.end(), mesh);
  result.distance = std::numeric_limits<double>::infinity();
  // The mean of all the points is interior and, unlike the centroid of the four affinely
  // independent ones (which may be coplanar up to rounding, e.g. a parallelogram of sums),
  // well away from every facet plane, so it orients the facets reliably.
  Eigen::Vector3d inside = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : input) inside += p;
  inside /= static_cast<double>(input.size());
  auto eigen = [](const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); };
  for (const auto face : mesh.faces()) {
    const auto h = mesh.halfedge(face);
    const Eigen::Vector3d a = eigen(mesh.point(mesh.target(h)));
    const Eigen::Vector3d b = eigen(mesh.point(mesh.target(mesh.next(h))));
    const Eigen::Vector3d c = eigen(mesh.point(mesh.target(mesh.next(mesh.next(h)))));
    Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.dot(inside - a) > 0.0) normal = -normal;  // outward
    result.volume += std::abs(normal.dot(a - inside)) / 6.0;
    const double length = normal.norm();
    // A normal that underflows belongs to a facet too thin to measure: count it at distance 0.
    result.distance = std::min(result.distance, length > 0.0 ? normal.dot(a) / length : 0.0);
  }
  if (keep_vertices)
    for (const auto vertex : mesh.vertices()) result.vertices.push_back(eigen(mesh.point(vertex)));
  return result;
}

/// A fast certified path for the common case, with interval arithmetic on the exact wrenches
/// `p_i` (rigorous enclosures of the exact values, no construction). The polar cone
/// `N = {n : n . p_i <= 0 for all i}` is {0} iff the grasp is FC; when it is pointed and not
/// {0} its extreme rays are normals `p_i x p_j` of planes through two wrenches with every
/// wrench on one side, and when it is not pointed every wrench lies in one plane through the
/// origin (then every `det(p_i, p_j, p_k)` is exactly zero). So:
/// * every pair `(i, j)` has some `k` with `det(p_i, p_j, p_k)` certainly positive and some
///   with it certainly negative: no extreme ray, not flat: force closure;
/// * otherwise the pairs with every determinant certainly of one sign (or the pair's own
///   zero) give extreme rays; if their sum `n` has `n . p_k` certainly negative for every k,
///   the origin is strictly separated: not in equilibrium, certificate `n`.
/// Anything uncertain (marginal grasps, flat or nearly flat sets, parallel wrenches) returns
/// nothing and the exact hull decides.
std::optional<Exact_hull_decision> filtered_decision(const Grasp_2& grasp) {
  // Unprotected intervals under one rounding-mode guard for the whole filter (the plain
  // doubles computed under it only build a candidate normal that is then checked rigorously).
  CGAL::Protect_FPU_rounding<true> upward;
  using detail::Interval;
  using Point = std::array<Interval, 3>;
  std::vector<Point> points;
  points.reserve(2 * grasp.contacts.size());
  const Interval ox(grasp.origin.x()), oy(grasp.origin.y());
  auto add = [&](const Interval& rx, const Interval& ry, const Interval& vx, const Interval& vy) {
    points.push_back({vx, vy, rx * vy - ry * vx});
  };
  for (const Contact_2& contact : grasp.contacts) {
    const Interval rx = Interval(contact.point.x()) - ox, ry = Interval(contact.point.y()) - oy;
    const Planar_cone_edges<Interval> cone = cone_edges<Interval>(contact);
    for (int side = 0; side < cone.count; ++side) add(rx, ry, cone.edges[side][0], cone.edges[side][1]);
  }
  for (const Point& p : points)
    for (const Interval& coordinate : p)
      if (!CGAL::is_finite(coordinate.inf()) || !CGAL::is_finite(coordinate.sup())) return std::nullopt;
  const std::size_t count = points.size();
  if (count < 4) return std::nullopt;  // never FC; the exact path gives the status and certificate
  auto cross = [](const Point& a, const Point& b) {
    return Point{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto dot = [](const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  bool force_closure = true;
  Eigen::Vector3d rays = Eigen::Vector3d::Zero();  // sum of the one-sided normals, oriented outward
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j) {
      const Point normal = cross(points[i], points[j]);
      bool positive = false, negative = false, uncertain = false;
      for (std::size_t k = 0; k < count && !(positive && negative); ++k) {
        if (k == i || k == j) continue;
        const Interval side = dot(normal, points[k]);
        if (side.inf() > 0.0) positive = true;
        else if (side.sup() < 0.0) negative = true;
        else uncertain = true;
      }
      if (positive && negative) continue;
      force_closure = false;
      if (uncertain || (!positive && !negative)) return std::nullopt;
      Eigen::Vector3d direction(CGAL::to_double(normal[0]), CGAL::to_double(normal[1]), CGAL::to_double(normal[2]));
      const double length = direction.norm();
      if (!(length > 0.0)) return std::nullopt;
      rays += (positive ? -1.0 : 1.0) * direction / length;  // the wrenches on its negative side
    }
  Exact_hull_decision decision;
  decision.dimension = 3;
  if (force_closure) {
    decision.closure = Closure::force_closure;
    for (std::size_t i = 0; i < count; ++i) decision.vertex_edges.push_back(static_cast<int>(i));
    return decision;
  }
  const Point n{Interval(rays.x()), Interval(rays.y()), Interval(rays.z())};
  for (const Point& p : points)
    if (!(dot(n, p).sup() < 0.0)) return std::nullopt;
  decision.closure = Closure::not_in_equilibrium;
  decision.separating_normal = unit(rays);
  return decision;
}

}  // namespace

Exact_hull_decision decide_planar_hull(const Grasp_2& grasp, bool use_filter) {
  if (use_filter)
    if (std::optional<Exact_hull_decision> filtered = filtered_decision(grasp)) return *std::move(filtered);
  const std::vector<Exact_cone_edge> edges = exact_cone_edges(grasp);
  const std::vector<Exact_point> points = exact_wrench_points(grasp, edges);
  Exact_hull_decision decision;
  const auto [dimension, frame] = affine_frame(points);
  decision.dimension = dimension;
  switch (dimension) {
    case 0:  // a single wrench (its force is never zero): not in equilibrium
      decision.closure = Closure::not_in_equilibrium;
      decision.separating_normal = unit(-to_eigen(points[0] - Exact_point(CGAL::ORIGIN)));
      break;
    case 1: decide_collinear(points, frame, decision); break;
    case 2: decide_coplanar(points, frame, decision); break;
    default: decide_full(points, frame, decision); break;
  }
  return decision;
}

}  // namespace detail

namespace {

/// The floating-point measures of `check_hull` (unit edges, torques divided by r_max); for an
/// FC grasp also narrows the spanning set to the edges whose wrenches are hull vertices.
void measure_hull(const Grasp_2& grasp, const Hull_options& options, const std::vector<Eigen::Vector3d>& columns,
                  Verdict& verdict, std::vector<int>& spanning_edges) {
  const detail::Float_hull union_hull = detail::float_hull(columns, true);
  verdict.quality.volume = union_hull.volume;
  if (verdict.closure == Closure::marginal) {
    verdict.quality.r_ball_l1 = 0.0;
    verdict.quality.r_ball_linf = 0.0;
  }
  if (verdict.closure != Closure::force_closure) return;
  if (union_hull.dimension == 3) {
    spanning_edges.clear();
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (std::find(union_hull.vertices.begin(), union_hull.vertices.end(), columns[i]) != union_hull.vertices.end())
        spanning_edges.push_back(static_cast<int>(i));
  }
  verdict.quality.r_ball_l1 = std::max(0.0, union_hull.distance);
  if (!options.compute_linf) return;
  if (static_cast<int>(grasp.contacts.size()) > options.linf_max_contacts) {
    verdict.note = "r_ball_linf not computed: more than " + std::to_string(options.linf_max_contacts) + " contacts";
    return;
  }
  // Minkowski sum over contacts of {0} and the contact's wrenches, pruned to its hull's
  // vertices after each contact (the sum of convex hulls is the hull of the vertex sums).
  std::vector<Eigen::Vector3d> sum{Eigen::Vector3d::Zero()};
  detail::Float_hull sum_hull;
  std::size_t column = 0;
  for (const Contact_2& contact : grasp.contacts) {
    const std::size_t count = contact.mu == 0.0 ? 1 : 2;
    std::vector<Eigen::Vector3d> next;
    next.reserve(sum.size() * (count + 1));
    for (const Eigen::Vector3d& s : sum) {
      next.push_back(s);
      for (std::size_t j = 0; j < count; ++j) next.push_back(s + columns[column + j]);
    }
    column += count;
    sum_hull = detail::float_hull(next, true);
    sum = sum_hull.vertices;
  }
  verdict.quality.r_ball_linf = std::max(0.0, sum_hull.distance);  // NaN (flat) gives 0
}

}  // namespace

Verdict check_hull(const Grasp_2& grasp, const Hull_options& options) {
  detail::validate_planar_grasp(grasp, "hull");
  const detail::Exact_hull_decision decision = detail::decide_planar_hull(grasp);
  Verdict verdict;
  verdict.method = Method::hull;
  verdict.exact = true;
  verdict.tolerance = 0.0;
  verdict.closure = decision.closure;

  const Wrenches_2 wrenches = primitive_wrenches(grasp);
  std::vector<Eigen::Vector3d> columns(wrenches.cols());
  for (Eigen::Index i = 0; i < wrenches.cols(); ++i) columns[i] = wrenches.col(i);
  std::vector<int> spanning_edges = decision.vertex_edges;
  if (options.compute_measures) measure_hull(grasp, options, columns, verdict, spanning_edges);

  Planar_wrench_certificate& certificate = verdict.certificate.emplace<Planar_wrench_certificate>();
  if (decision.closure == Closure::force_closure) {
    for (int edge : spanning_edges) {
      Vector3 wrench = wrenches.col(edge);
      wrench[2] *= grasp.r_max;  // torque about o in grasp units
      certificate.spanning.push_back(wrench);
    }
  } else {
    certificate.unresisted_wrench = -decision.separating_normal;
    if (decision.dimension < 3)
      verdict.note = "the primitive wrenches are flat (affine dimension " + std::to_string(decision.dimension) + ")";
  }
  return verdict;
}

}  // namespace poinsot

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/intersections.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <string>

namespace poinsot {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

std::vector<Point> to_cgal(const std::vector<Vector2>& vertices) {
  std::vector<Point> points;
  points.reserve(vertices.size());
  for (const Vector2& v : vertices) points.emplace_back(v.x(), v.y());
  return points;
}

/// names the first pair of non-adjacent edges that touch, or adjacent edges that overlap
/// (exact predicates). Only called once `is_simple_2` said no.
std::string describe_self_intersection(const std::vector<Point>& points) {
  const std::size_t n = points.size();
  auto edge = [&](std::size_t i) { return Segment(points[i], points[(i + 1) % n]); };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent) {
        if (CGAL::do_intersect(edge(i), edge(j)))
          return "polygon is not simple: edge " + std::to_string(i) + " meets edge " + std::to_string(j);
      } else {
        // Adjacent edges may only share their common vertex: fold-backs overlap.
        const std::size_t shared = (j == i + 1) ? j : i;
        const Point& before = points[(shared + n - 1) % n];
        const Point& at = points[shared];
        const Point& after = points[(shared + 1) % n];
        if (CGAL::collinear(before, at, after) && !CGAL::collinear_are_ordered_along_line(before, at, after))
          return "polygon is not simple: edges " + std::to_string(i) + " and " + std::to_string(j) +
                 " fold back on each other at vertex " + std::to_string(shared);
      }
    }
  }
  return "polygon is not simple";
}

}  // namespace

Polygon_2::Polygon_2(std::vector<Vector2> vertices) : m_vertices(std::move(vertices)) {
  if (m_vertices.size() >= 2 && m_vertices.front() == m_vertices.back()) m_vertices.pop_back();
  if (m_vertices.size() < 3) throw Error("polygon needs at least 3 vertices, has " + std::to_string(m_vertices.size()));
  for (std::size_t i = 0; i < m_vertices.size(); ++i)
    if (!m_vertices[i].allFinite()) throw Error("polygon vertex " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < m_vertices.size(); ++i)
    if (m_vertices[i] == vertex(i + 1))
      throw Error("polygon edge " + std::to_string(i) + " has zero length (vertices " + std::to_string(i) + " and " +
                  std::to_string((i + 1) % m_vertices.size()) + " coincide)");
  std::vector<Point> points = to_cgal(m_vertices);
  if (!CGAL::is_simple_2(points.begin(), points.end(), Kernel())) throw Error(describe_self_intersection(points));
  if (CGAL::orientation_2(points.begin(), points.end(), Kernel()) == CGAL::CLOCKWISE) {
    std::reverse(m_vertices.begin(), m_vertices.end());
    m_was_reversed = true;
  }
  // Area and centroid by the shoelace formula, relative to the first vertex for accuracy.
  const Vector2 base = m_vertices.front();
  double twice_area = 0.0;
  Vector2 weighted = Vector2::Zero();
  for (std::size_t i = 0; i < size(); ++i) {
    const Vector2 a = vertex(i) - base, b = vertex(i + 1) - base;
    const double w = cross(a, b);
    twice_area += w;
    weighted += w * (a + b);
    m_perimeter += (vertex(i + 1) - vertex(i)).norm();
  }
  m_area = 0.5 * twice_area;
  m_centroid = base + weighted / (3.0 * twice_area);
  Eigen::AlignedBox2d box;
  for (const Vector2& v : m_vertices) box.extend(v);
  m_size_scale = box.sizes().maxCoeff();
}

double Polygon_2::max_distance_from(const Vector2& point) const {
  double largest = 0.0;
  for (const Vector2& v : m_vertices) largest = std::max(largest, (v - point).norm());
  return largest;
}

namespace {
double distance_to_segment(const Vector2& p, const Vector2& a, const Vector2& b) {
  const Vector2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}
}  // namespace

double Polygon_2::distance_to_boundary(const Vector2& point) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < size(); ++i) best = std::min(best, distance_to_segment(point, vertex(i), vertex(i + 1)));
  return best;
}

Vector2 Polygon_2::inward_normal(std::size_t edge) const {
  // Counter-clockwise boundary: the interior is on the left, i.e. along perp(edge).
  return perp(vertex(edge + 1) - vertex(edge)).normalized();
}

}  // namespace poinsot

#pragma once
/// \file polygon.h
/// Simple planar polygons: the outline of a planar part.

#include <poinsot/geometry/types.h>

#include <vector>

namespace poinsot {

/// A validated simple polygon, stored counter-clockwise. Construction checks (exactly, with
/// CGAL predicates on the input doubles) that there are at least 3 vertices, all finite, no
/// zero-length edge, and that the boundary does not touch or cross itself; it throws `Error`
/// naming the offending vertex or edges otherwise. A clockwise input is reversed (the part is
/// the same; `was_reversed()` says so). A repeated closing vertex (first == last) is dropped.
class Polygon_2 {
 public:
  explicit Polygon_2(std::vector<Vector2> vertices);

  const std::vector<Vector2>& vertices() const { return m_vertices; }
  std::size_t size() const { return m_vertices.size(); }
  const Vector2& vertex(std::size_t i) const { return m_vertices[i % m_vertices.size()]; }
  bool was_reversed() const { return m_was_reversed; }

  /// returns the (positive) area. Floating point.
  double area() const { return m_area; }
  /// returns the area centroid (the centre of mass of a uniform plate). Floating point.
  const Vector2& centroid() const { return m_centroid; }
  /// returns the perimeter length. Floating point.
  double perimeter() const { return m_perimeter; }
  /// returns the largest distance from `point` to the polygon (reached at a vertex).
  double max_distance_from(const Vector2& point) const;
  /// returns the Euclidean distance from `point` to the boundary. Floating point.
  double distance_to_boundary(const Vector2& point) const;
  /// returns the unit inward normal of edge i (vertex i to i+1).
  Vector2 inward_normal(std::size_t edge) const;
  /// returns the polygon's diameter-like size (largest bounding-box extent), used to scale
  /// tolerances.
  double size_scale() const { return m_size_scale; }

 private:
  std::vector<Vector2> m_vertices;
  bool m_was_reversed = false;
  double m_area = 0.0;
  Vector2 m_centroid = Vector2::Zero();
  double m_perimeter = 0.0;
  double m_size_scale = 0.0;
};

}  // namespace poinsot

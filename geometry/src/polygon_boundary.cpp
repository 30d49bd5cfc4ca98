#include <poinsot/geometry/polygon_boundary.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace poinsot {

Polygon_boundary::Polygon_boundary(Polygon_2 polygon, const Boundary_options& options)
    : m_polygon(std::move(polygon)) {
  const std::size_t n = m_polygon.size();
  // sp_j: cumulative perimeter fractions (thesis section 3.5, example 2).
  std::vector<double> lengths(n + 1, 0.0);
  for (std::size_t j = 0; j < n; ++j)
    lengths[j + 1] = lengths[j] + (m_polygon.vertex(j + 1) - m_polygon.vertex(j)).norm();
  const double perimeter = lengths[n];
  m_fractions.resize(n + 1);
  for (std::size_t j = 0; j <= n; ++j) m_fractions[j] = lengths[j] / perimeter;
  m_fractions[n] = 1.0;
  m_normals.reserve(n);
  for (std::size_t j = 0; j < n; ++j) m_normals.push_back(m_polygon.inward_normal(j));
  std::vector<double> corners(m_fractions.begin(), m_fractions.end() - 1);
  initialise(perimeter, m_polygon.centroid(), m_polygon.max_distance_from(m_polygon.centroid()), std::move(corners),
             options);
}

std::size_t Polygon_boundary::edge_at(double s) const {
  const double t = s - std::floor(s);
  const auto it = std::upper_bound(m_fractions.begin(), m_fractions.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - m_fractions.begin());
  return std::min(k == 0 ? 0 : k - 1, m_polygon.size() - 1);
}

Boundary_point Polygon_boundary::evaluate(double s) const {
  const std::size_t k = edge_at(s);
  const Vector2& a = m_polygon.vertex(k);
  const Vector2& b = m_polygon.vertex(k + 1);
  // c = p_k + (s - sp_k) (p_k+1 - p_k) / (sp_k+1 - sp_k).
  const double t = std::clamp((s - m_fractions[k]) / (m_fractions[k + 1] - m_fractions[k]), 0.0, 1.0);
  return {a + t * (b - a), m_normals[k], true};
}

std::string Polygon_boundary::description() const {
  return "polygon with " + std::to_string(m_polygon.size()) + " vertices";
}

}  // namespace poinsot

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/planar_boundary.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace poinsot {
namespace {

/// returns `s` modulo 1 in [0, 1).
double wrap(double s) {
  double wrapped = s - std::floor(s);
  return wrapped >= 1.0 ? 0.0 : wrapped;
}

}  // namespace

Boundary_point Planar_boundary::at(double s) const {
  if (!std::isfinite(s)) throw Error("boundary parameter s is not finite");
  const double t = wrap(s);
  Boundary_point result = evaluate(t);
  result.valid = m_allow_corners || distance_to_corner(t) >= m_corner_margin;
  return result;
}

double Planar_boundary::circular_distance(double a, double b) {
  const double d = wrap(a - b);
  return std::min(d, 1.0 - d);
}

double Planar_boundary::distance_to_corner(double s) const {
  if (m_corners.empty()) return std::numeric_limits<double>::infinity();
  const double t = wrap(s);
  // The nearest corner is next to t in the sorted list, circularly.
  const auto next = std::lower_bound(m_corners.begin(), m_corners.end(), t);
  const double after = next == m_corners.end() ? m_corners.front() : *next;
  const double before = next == m_corners.begin() ? m_corners.back() : *(next - 1);
  return m_perimeter * std::min(circular_distance(t, after), circular_distance(t, before));
}

void Planar_boundary::initialise(double perimeter, const Vector2& centroid, double r_max, std::vector<double> corners,
                                 const Boundary_options& options) {
  m_perimeter = perimeter;
  m_centroid = centroid;
  m_r_max = r_max > 0.0 ? r_max : 1.0;
  m_corners = std::move(corners);
  std::sort(m_corners.begin(), m_corners.end());
  m_allow_corners = options.allow_corners;
  if (options.corner_margin && !(std::isfinite(*options.corner_margin) && *options.corner_margin >= 0.0))
    throw Error("corner margin must be finite and >= 0");
  m_corner_margin = options.corner_margin ? *options.corner_margin : 0.005 * perimeter;
}

}  // namespace poinsot

#include <poinsot/geometry/ellipse_boundary.h>
#include <poinsot/geometry/error.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace poinsot {
namespace {
constexpr int intervals = 1024;
constexpr double two_pi = 2.0 * std::numbers::pi;
}  // namespace

Ellipse_boundary::Ellipse_boundary(double rx, double ry, const Vector2& centre, const Boundary_options& options)
    : m_rx(rx), m_ry(ry), m_centre(centre) {
  if (!(std::isfinite(rx) && rx > 0.0 && std::isfinite(ry) && ry > 0.0))
    throw Error("ellipse radii must be finite and positive, got " + std::to_string(rx) + ", " + std::to_string(ry));
  if (!centre.allFinite()) throw Error("ellipse centre is not finite");
  // Cumulative arc length by Simpson's rule on each interval.
  m_cumulative.assign(intervals + 1, 0.0);
  const double h = two_pi / intervals;
  for (int k = 0; k < intervals; ++k) {
    const double a = k * h;
    m_cumulative[k + 1] = m_cumulative[k] + h / 6.0 * (speed(a) + 4.0 * speed(a + 0.5 * h) + speed(a + h));
  }
  initialise(m_cumulative.back(), centre, std::max(rx, ry), {}, options);
}

double Ellipse_boundary::speed(double angle) const {
  const double dx = m_rx * std::sin(angle), dy = m_ry * std::cos(angle);
  return std::sqrt(dx * dx + dy * dy);
}

double Ellipse_boundary::angle_at(double s) const {
  const double t = s - std::floor(s);
  const double target = t * perimeter();
  const auto it = std::upper_bound(m_cumulative.begin(), m_cumulative.end(), target);
  const int k = std::clamp(static_cast<int>(it - m_cumulative.begin()) - 1, 0, intervals - 1);
  const double h = two_pi / intervals;
  const double a = k * h;
  const double span = m_cumulative[k + 1] - m_cumulative[k];
  double angle = a + h * (target - m_cumulative[k]) / span;
  // Newton on L(angle) = target, L integrated by Simpson from the interval's start (two
  // steps from the linear guess reach about 1e-15 relative on 1024 intervals).
  const double speed_a = speed(a);
  for (int step = 0; step < 2; ++step) {
    const double speed_angle = speed(angle);
    const double length = m_cumulative[k] + (angle - a) / 6.0 * (speed_a + 4.0 * speed(0.5 * (a + angle)) + speed_angle);
    angle -= (length - target) / speed_angle;
    angle = std::clamp(angle, a, a + h);
  }
  return angle >= two_pi ? angle - two_pi : angle;
}

Boundary_point Ellipse_boundary::evaluate(double s) const {
  const double angle = angle_at(s);
  const double c = std::cos(angle), sn = std::sin(angle);
  const Vector2 point = m_centre + Vector2(m_rx * c, m_ry * sn);
  // Inward normal -(ry cos th, rx sin th), normalised per point (SPEC 4).
  const Vector2 normal = -Vector2(m_ry * c, m_rx * sn).normalized();
  return {point, normal, true};
}

std::optional<Vector2> Ellipse_boundary::normals_meet_at() const {
  if (m_rx == m_ry) return m_centre;
  return std::nullopt;
}

std::vector<Vector2> Ellipse_boundary::outline() const {
  std::vector<Vector2> points;
  constexpr int count = 256;
  points.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double angle = two_pi * k / count;
    points.push_back(m_centre + Vector2(m_rx * std::cos(angle), m_ry * std::sin(angle)));
  }
  return points;
}

std::string Ellipse_boundary::description() const {
  std::ostringstream text;
  text << (m_rx == m_ry ? "circle of radius " : "ellipse ") << m_rx;
  if (m_rx != m_ry) text << " x " << m_ry;
  return text.str();
}

}  // namespace poinsot

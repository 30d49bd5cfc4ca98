#pragma once
// Grasps shared by the planar baseline tests (SPEC 5 reference cases and small hand-made ones).

#include <poinsot/geometry/grasp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace poinsot::test {

inline Contact_2 contact(double x, double y, double nx, double ny, double mu = 0.0) { return {{x, y}, {nx, ny}, mu}; }

/// Trinkle's rectangle (SPEC 5), frictionless; contact 4 pushes along `-normal_4`'s opposite,
/// i.e. its inward normal is `normal_4` (e.g. (-cos a, -sin a), or exactly (-4, -7) / (0, -1)
/// at the two ends of the FC interval atan(7/4) < a < pi/2).
inline Grasp_2 trinkle(const Vector2& normal_4) {
  return make_grasp({contact(-1, -2, 0, 1), contact(0, -2, 0, 1), contact(-1.5, -1.75, 1, 0),
                     contact(0, 0, normal_4.x(), normal_4.y())});
}

/// The point of the ellipse rx = 2, ry = 1 at angle `theta` with its inward normal (SPEC 4/5).
inline Contact_2 ellipse_contact(double theta, double mu) {
  const Vector2 point(2.0 * std::cos(theta), std::sin(theta));
  const Vector2 normal = -Vector2(std::cos(theta), 2.0 * std::sin(theta)).normalized();
  return {point, normal, mu};
}

/// An ellipse grasp about the ellipse's centre, r_max = 2 (its largest radius).
inline Grasp_2 ellipse_grasp(const std::vector<double>& angles, double mu) {
  std::vector<Contact_2> contacts;
  for (double theta : angles) contacts.push_back(ellipse_contact(theta, mu));
  return make_grasp(std::move(contacts), nullptr, Vector2::Zero(), 2.0);
}

/// Two antipodal contacts at (-1, 0) and (1, 0) pushing towards each other, about o = 0,
/// r_max = 1.
inline Grasp_2 antipodal(double mu) {
  return make_grasp({contact(-1, 0, 1, 0, mu), contact(1, 0, -1, 0, mu)}, nullptr, Vector2::Zero(), 1.0);
}

}  // namespace poinsot::test

namespace poinsot::test {

/// Brute force: the signed distance from the origin to the nearest facet plane of the hull of
/// `points` (every plane through three of them with all the points on one side), positive
/// when the origin is strictly inside. Full-dimensional sets only; O(n^4): small sets only.
inline double brute_force_distance(const std::vector<Eigen::Vector3d>& points) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        Eigen::Vector3d normal = (points[j] - points[i]).cross(points[k] - points[i]);
        if (normal.norm() < 1e-12) continue;
        normal.normalize();
        double low = std::numeric_limits<double>::infinity(), high = -low;
        for (const Eigen::Vector3d& p : points) {
          const double side = normal.dot(p - points[i]);
          low = std::min(low, side), high = std::max(high, side);
        }
        if (high <= 1e-12) best = std::min(best, normal.dot(points[i]));
        else if (low >= -1e-12) best = std::min(best, -normal.dot(points[i]));
      }
  return best;
}

}  // namespace poinsot::test

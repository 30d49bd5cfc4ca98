#include <poinsot/geometry/friction_cone.h>

#include <cmath>
#include <numbers>

namespace poinsot {

std::array<Vector3, 2> tangent_frame(const Vector3& unit_normal) {
  int least_aligned = 0;
  for (int axis = 1; axis < 3; ++axis)
    if (std::abs(unit_normal[axis]) < std::abs(unit_normal[least_aligned])) least_aligned = axis;
  const Vector3 t1 = Vector3::Unit(least_aligned).cross(unit_normal).normalized();
  return {t1, unit_normal.cross(t1)};
}

std::vector<Vector3> cone_edges(const Contact_3& contact, const Cone_options_3& options) {
  const Vector3 zhat = unit_normal(contact);
  if (contact.mu == 0.0) return {zhat};
  const auto [t1, t2] = tangent_frame(zhat);
  std::vector<Vector3> edges(options.edges);
  for (int j = 0; j < options.edges; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / options.edges + options.phase;
    edges[j] = zhat + contact.mu * (std::cos(angle) * t1 + std::sin(angle) * t2);
  }
  return edges;
}

}  // namespace poinsot

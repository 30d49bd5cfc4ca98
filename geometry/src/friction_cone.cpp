#include "pyramid_edges.h"

#include <poinsot/geometry/friction_cone.h>

#include <cmath>

namespace poinsot {

std::array<Vector3, 2> tangent_frame(const Vector3& unit_normal) {
  int least_aligned = 0;
  for (int axis = 1; axis < 3; ++axis)
    if (std::abs(unit_normal[axis]) < std::abs(unit_normal[least_aligned])) least_aligned = axis;
  const Vector3 t1 = Vector3::Unit(least_aligned).cross(unit_normal).normalized();
  return {t1, unit_normal.cross(t1)};
}

std::vector<Vector3> cone_edges(const Contact_3& contact, const Cone_options_3& options) {
  std::vector<Vector3> edges;
  edges.reserve(contact.mu == 0.0 ? 1 : static_cast<std::size_t>(options.edges));
  detail::for_each_cone_edge(contact, options, [&](const Vector3& edge) { edges.push_back(edge); });
  return edges;
}

}  // namespace poinsot

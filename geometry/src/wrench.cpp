#include <poinsot/geometry/wrench.h>

#include "pyramid_edges.h"

#include <cmath>

namespace poinsot {

Wrenches_2 primitive_wrenches(const Grasp_2& grasp) {
  Wrenches_2 wrenches(3, 2 * grasp.contacts.size());
  Eigen::Index column = 0;
  for (const Contact_2& contact : grasp.contacts) {
    const Vector2 lever = (contact.point - grasp.origin) / grasp.r_max;
    const Cone_edges_2 cone = unit_cone_edges(contact);
    for (int j = 0; j < cone.count; ++j)
      wrenches.col(column++) << cone.edges[j], cross(lever, cone.edges[j]);
  }
  wrenches.conservativeResize(3, column);
  return wrenches;
}

namespace {

/// returns `v` times the power of two that brings its largest coordinate into [1, 2): an exact
/// positive multiple of `v` (barring coordinates below 2^-1074 of the largest), so that a
/// normal of length 1e-300 or 1e300 keeps its exact direction and a usable magnitude.
Vector3 power_of_two_scaled(const Vector3& v) {
  const int exponent = std::ilogb(v.cwiseAbs().maxCoeff());
  return {std::ldexp(v.x(), -exponent), std::ldexp(v.y(), -exponent), std::ldexp(v.z(), -exponent)};
}

}  // namespace

void primitive_wrench_sources(const Grasp_3& grasp, const Cone_options_3& options,
                              std::vector<Primitive_wrench_3>& sources) {
  sources.clear();
  for (int i = 0; i < static_cast<int>(grasp.contacts.size()); ++i) {
    const Contact_3& contact = grasp.contacts[i];
    const Vector3 zhat = unit_normal(contact);
    const Vector3 normal = power_of_two_scaled(contact.normal);
    if (contact.mu == 0.0) {
      sources.push_back({i, contact.point, zhat, normal, 0.0});
    } else {
      detail::for_each_cone_edge(contact, options, [&](const Vector3& edge) {
        sources.push_back({i, contact.point, edge, edge, 0.0});
      });
    }
    if (contact.model == Contact_model::soft) {
      sources.push_back({i, contact.point, zhat, normal, contact.torsion});
      sources.push_back({i, contact.point, zhat, normal, -contact.torsion});
    }
  }
}

std::vector<Primitive_wrench_3> primitive_wrench_sources(const Grasp_3& grasp, const Cone_options_3& options) {
  std::vector<Primitive_wrench_3> sources;
  primitive_wrench_sources(grasp, options, sources);
  return sources;
}

Wrenches_3 primitive_wrenches(const Grasp_3& grasp, const Cone_options_3& options) {
  const std::vector<Primitive_wrench_3> sources = primitive_wrench_sources(grasp, options);
  Wrenches_3 wrenches(6, static_cast<Eigen::Index>(sources.size()));
  for (std::size_t j = 0; j < sources.size(); ++j) {
    const Primitive_wrench_3& w = sources[j];
    const Vector3 lever = (w.point - grasp.origin) / grasp.r_max;
    wrenches.col(static_cast<Eigen::Index>(j)) << w.force, lever.cross(w.force) + (w.pitch / grasp.r_max) * w.force;
  }
  return wrenches;
}

}  // namespace poinsot

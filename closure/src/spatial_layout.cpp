#include "spatial_layout.h"

#include <cmath>

namespace poinsot::detail {

void lay_out(const Grasp_3& grasp, const Spatial_options& options, Spatial_layout& layout) {
  const int n = static_cast<int>(grasp.contacts.size());
  primitive_wrench_sources(grasp, options.cone, layout.sources);
  layout.points.clear();
  layout.zhat.clear();
  layout.frictionless.clear();
  for (int i = 0; i < n; ++i) {
    layout.points.push_back(grasp.contacts[i].point);
    layout.zhat.push_back(unit_normal(grasp.contacts[i]));
    layout.frictionless.push_back(grasp.contacts[i].mu == 0.0);
  }
  const Eigen::Index columns = static_cast<Eigen::Index>(layout.sources.size());
  layout.torque_scale = std::ldexp(1.0, -std::ilogb(grasp.r_max));
  layout.wrenches.resize(6, columns);
  layout.lp_wrenches.resize(6, columns);
  layout.own_edge_columns.clear();
  layout.own_edge_offsets.assign(1, 0);
  layout.pyramid_edges = 0;
  for (Eigen::Index j = 0; j < columns; ++j) {
    const Primitive_wrench_3& w = layout.sources[j];
    // The sources come in contact order: each contact's own edges are one run of columns.
    while (static_cast<int>(layout.own_edge_offsets.size()) <= w.contact)
      layout.own_edge_offsets.push_back(static_cast<int>(layout.own_edge_columns.size()));
    if (w.pitch == 0.0) layout.own_edge_columns.push_back(static_cast<int>(j));
    if (w.pitch == 0.0 && w.direction == w.force) ++layout.pyramid_edges;
    const Vector3 torque = (w.point - grasp.origin).cross(w.force) + w.pitch * w.force;
    layout.wrenches.col(j) << w.force, torque / grasp.r_max;
    layout.lp_wrenches.col(j) << w.force, layout.torque_scale * torque;
  }
  while (static_cast<int>(layout.own_edge_offsets.size()) <= n)
    layout.own_edge_offsets.push_back(static_cast<int>(layout.own_edge_columns.size()));
}

Vector6 grasp_units_wrench(const Vector6& scaled, double r_max) {
  Vector6 wrench = scaled;
  wrench.tail<3>() *= r_max;
  return wrench;
}

Eigen::VectorXd grasp_units_separator(Eigen::VectorXd y, const Spatial_layout& layout) {
  y.tail(3) *= layout.torque_scale;
  return y;
}

Eigen::VectorXd unresisted_about_origin(const Eigen::VectorXd& y, const Vector3& reference, const Vector3& origin) {
  // w_ref = (f, t_o - (reference - o) x f), so y . w_ref = (y_f + r x y_t) . f + y_t . t_o.
  const Vector3 r = reference - origin;
  const Vector3 y_force = y.head<3>(), y_torque = y.segment<3>(3);
  Eigen::VectorXd about_origin(6);
  about_origin << y_force + r.cross(y_torque), y_torque;
  const double length = about_origin.norm();
  if (length > 0.0) about_origin /= length;
  return about_origin;
}

}  // namespace poinsot::detail

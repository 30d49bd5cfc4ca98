#include <poinsot/geometry/wrench.h>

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

Wrenches_3 primitive_wrenches(const Grasp_3& grasp, const Cone_options_3& options) {
  std::vector<Vector6> columns;
  for (const Contact_3& contact : grasp.contacts) {
    const Vector3 lever = (contact.point - grasp.origin) / grasp.r_max;
    for (const Vector3& edge : cone_edges(contact, options)) {
      Vector6 wrench;
      wrench << edge, lever.cross(edge);
      columns.push_back(wrench);
    }
  }
  Wrenches_3 wrenches(6, columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) wrenches.col(i) = columns[i];
  return wrenches;
}

}  // namespace poinsot

#include "planar_exact_wrenches.h"

#include <poinsot/geometry/friction_cone.h>

namespace poinsot::detail {

std::vector<Exact_cone_edge> exact_cone_edges(const Grasp_2& grasp) {
  std::vector<Exact_cone_edge> edges;
  edges.reserve(2 * grasp.contacts.size());
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    const Planar_cone_edges<Exact_number> cone = cone_edges<Exact_number>(grasp.contacts[i]);
    for (int side = 0; side < cone.count; ++side)
      edges.push_back({static_cast<int>(i), cone.edges[side][0], cone.edges[side][1]});
  }
  return edges;
}

CGAL::Sign exact_moment_sign(const Vector2& point, const Exact_cone_edge& edge, const Vector2& about) {
  const Exact_number rx = Exact_number(point.x()) - Exact_number(about.x());
  const Exact_number ry = Exact_number(point.y()) - Exact_number(about.y());
  return CGAL::compare(rx * edge.y, ry * edge.x);
}

std::vector<Exact_kernel::Point_3> exact_wrench_points(const Grasp_2& grasp, const std::vector<Exact_cone_edge>& edges) {
  std::vector<Exact_kernel::Point_3> points;
  points.reserve(edges.size());
  const Exact_number ox(grasp.origin.x()), oy(grasp.origin.y());
  for (const Exact_cone_edge& edge : edges) {
    const Vector2& c = grasp.contacts[edge.contact].point;
    const Exact_number rx = Exact_number(c.x()) - ox, ry = Exact_number(c.y()) - oy;
    points.emplace_back(edge.x, edge.y, rx * edge.y - ry * edge.x);
  }
  return points;
}

}  // namespace poinsot::detail

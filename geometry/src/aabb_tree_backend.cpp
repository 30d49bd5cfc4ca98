/// CGAL AABB_tree backend of Ray_scene: the structure a CGAL user would pick for ray queries
/// on a triangle soup. Triangles are built on the fly from the scene's indexed meshes (no
/// copy per primitive); the tree and its distance-query accelerator are built in `build`,
/// so that concurrent const queries never trigger a lazy construction.

#include "ray_scene_backend.h"

#include <CGAL/AABB_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>

namespace poinsot::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Triangle_3 = Kernel::Triangle_3;

/// Primitive id: geometry id in the high 32 bits, triangle index in the low ones.
using Primitive_id = std::uint64_t;

Point_3 to_point(const Vector3& p) { return {p.x(), p.y(), p.z()}; }
Vector3 to_vector(const Point_3& p) { return {p.x(), p.y(), p.z()}; }

struct Triangle_map {
  using key_type = Primitive_id;
  using value_type = Triangle_3;
  using reference = Triangle_3;
  using category = boost::readable_property_map_tag;
  const std::vector<Triangle_mesh>* meshes = nullptr;
  friend Triangle_3 get(const Triangle_map& map, Primitive_id id) {
    const auto [a, b, c] = (*map.meshes)[id >> 32].corners(static_cast<std::uint32_t>(id));
    return {to_point(a), to_point(b), to_point(c)};
  }
};

struct Reference_point_map {
  using key_type = Primitive_id;
  using value_type = Point_3;
  using reference = Point_3;
  using category = boost::readable_property_map_tag;
  const std::vector<Triangle_mesh>* meshes = nullptr;
  friend Point_3 get(const Reference_point_map& map, Primitive_id id) {
    const Triangle_mesh& mesh = (*map.meshes)[id >> 32];
    return to_point(mesh.vertices[mesh.triangles[static_cast<std::uint32_t>(id)][0]]);
  }
};

using Primitive = CGAL::AABB_primitive<Primitive_id, Triangle_map, Reference_point_map, CGAL::Tag_true, CGAL::Tag_false>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;

class Aabb_tree_engine final : public Ray_backend_engine {
 public:
  void build(const std::vector<Triangle_mesh>& meshes) override {
    m_meshes = &meshes;
    m_ids.clear();
    for (std::size_t geometry = 0; geometry < meshes.size(); ++geometry)
      for (std::size_t i = 0; i < meshes[geometry].triangles.size(); ++i) {
        const auto [a, b, c] = meshes[geometry].corners(i);
        if (CGAL::collinear(to_point(a), to_point(b), to_point(c))) continue;  // CGAL rejects degenerate triangles
        m_ids.push_back((static_cast<Primitive_id>(geometry) << 32) | i);
      }
    m_tree.insert(m_ids.begin(), m_ids.end(), Triangle_map{&meshes}, Reference_point_map{&meshes});
    m_tree.build();
    m_tree.accelerate_distance_queries();
  }

  std::optional<Ray_hit> first_hit(const Ray& ray) const override {
    if (m_ids.empty()) return std::nullopt;
    const Vector3 start = ray.origin + ray.t_near * ray.direction;
    const Kernel::Ray_3 query(to_point(start), Kernel::Vector_3(ray.direction.x(), ray.direction.y(), ray.direction.z()));
    const auto intersection = m_tree.first_intersection(query);
    if (!intersection) return std::nullopt;
    const double squared_length = ray.direction.squaredNorm();
    double t;
    if (const Point_3* p = boost::get<Point_3>(&intersection->first)) {
      t = ray.t_near + (to_vector(*p) - start).dot(ray.direction) / squared_length;
    } else if (const Kernel::Segment_3* s = boost::get<Kernel::Segment_3>(&intersection->first)) {
      const double t0 = (to_vector(s->source()) - start).dot(ray.direction) / squared_length;
      const double t1 = (to_vector(s->target()) - start).dot(ray.direction) / squared_length;
      t = ray.t_near + std::max(0.0, std::min(t0, t1));
    } else {
      return std::nullopt;
    }
    if (t > ray.t_far) return std::nullopt;
    const Primitive_id id = intersection->second;
    Ray_hit hit;
    hit.t = t;
    hit.point = ray.origin + t * ray.direction;
    hit.geometry = static_cast<std::uint32_t>(id >> 32);
    hit.triangle = static_cast<std::uint32_t>(id);
    const Triangle_mesh& mesh = (*m_meshes)[hit.geometry];
    hit.normal = unit_triangle_normal(mesh, hit.triangle);
    barycentric(mesh, hit.triangle, hit.point, hit.u, hit.v);
    return hit;
  }

  bool occluded(const Ray& ray) const override {
    if (m_ids.empty()) return false;
    const Vector3 start = ray.origin + ray.t_near * ray.direction;
    if (std::isfinite(ray.t_far)) {
      const Vector3 end = ray.origin + ray.t_far * ray.direction;
      if (end == start) return false;
      return m_tree.do_intersect(Kernel::Segment_3(to_point(start), to_point(end)));
    }
    return m_tree.do_intersect(
        Kernel::Ray_3(to_point(start), Kernel::Vector_3(ray.direction.x(), ray.direction.y(), ray.direction.z())));
  }

  std::optional<Closest_point> closest_point(const Vector3& point, double max_distance) const override {
    if (m_ids.empty()) return std::nullopt;
    const auto [closest, id] = m_tree.closest_point_and_primitive(to_point(point));
    Closest_point result;
    result.geometry = static_cast<std::uint32_t>(id >> 32);
    result.triangle = static_cast<std::uint32_t>(id);
    // refine in double on the chosen triangle (same formula as the Embree backend)
    const auto [a, b, c] = (*m_meshes)[result.geometry].corners(result.triangle);
    result.point = closest_point_on_triangle(point, a, b, c);
    result.distance = (result.point - point).norm();
    if (result.distance > max_distance) return std::nullopt;
    return result;
  }

  void raw_first_hit_distances(std::span<const Ray> rays, std::span<double> t) const override {
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& ray = rays[i];
      const Vector3 start = ray.origin + ray.t_near * ray.direction;
      const auto intersection = m_tree.first_intersection(
          Kernel::Ray_3(to_point(start), Kernel::Vector_3(ray.direction.x(), ray.direction.y(), ray.direction.z())));
      t[i] = std::numeric_limits<double>::infinity();
      if (intersection)
        if (const Point_3* p = boost::get<Point_3>(&intersection->first))
          t[i] = ray.t_near + (to_vector(*p) - start).dot(ray.direction) / ray.direction.squaredNorm();
    }
  }

 private:
  static void barycentric(const Triangle_mesh& mesh, std::uint32_t triangle, const Vector3& p, double& u, double& v) {
    const auto [a, b, c] = mesh.corners(triangle);
    const Vector3 e1 = b - a, e2 = c - a, d = p - a;
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), dp1 = d.dot(e1), dp2 = d.dot(e2);
    const double denominator = d11 * d22 - d12 * d12;
    if (!(denominator > 0.0)) {
      u = v = 0.0;
      return;
    }
    u = (d22 * dp1 - d12 * dp2) / denominator;
    v = (d11 * dp2 - d12 * dp1) / denominator;
  }

  const std::vector<Triangle_mesh>* m_meshes = nullptr;
  std::vector<Primitive_id> m_ids;
  Tree m_tree;
};

}  // namespace

std::unique_ptr<Ray_backend_engine> make_aabb_tree_engine() { return std::make_unique<Aabb_tree_engine>(); }

}  // namespace poinsot::detail

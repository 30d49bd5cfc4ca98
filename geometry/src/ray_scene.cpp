#include "ray_scene_backend.h"

#include <poinsot/geometry/error.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace poinsot {

Vector3 closest_point_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c) {
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return a;  // degenerate triangle
  const double v = vb / sum, w = vc / sum;
  return a + v * ab + w * ac;
}

namespace detail {

Vector3 unit_triangle_normal(const Triangle_mesh& mesh, std::uint32_t triangle) {
  const Vector3 n = triangle_normal(mesh, triangle);
  const double length = n.norm();
  return length > 0.0 ? Vector3(n / length) : Vector3::Zero();
}

}  // namespace detail

struct Ray_scene::Impl {
  Ray_backend backend;
  std::vector<Triangle_mesh> meshes;
  std::unique_ptr<detail::Ray_backend_engine> engine;
  double magnitude = 0.0;  // largest absolute coordinate of the vertices (scales offsets)
  bool committed = false;
};

Ray_scene::Ray_scene(Ray_backend backend) : m_impl(std::make_unique<Impl>()) { m_impl->backend = backend; }
Ray_scene::~Ray_scene() = default;
Ray_scene::Ray_scene(Ray_scene&&) noexcept = default;
Ray_scene& Ray_scene::operator=(Ray_scene&&) noexcept = default;

std::uint32_t Ray_scene::add_mesh(const Triangle_mesh& mesh) {
  if (m_impl->committed) throw Error("ray scene: cannot add a mesh after commit");
  const std::string where = "ray scene mesh " + std::to_string(m_impl->meshes.size());
  if (mesh.triangles.empty()) throw Error(where + ": no triangles");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite()) throw Error(where + ": vertex " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (std::uint32_t index : mesh.triangles[i])
      if (index >= mesh.vertices.size())
        throw Error(where + ": triangle " + std::to_string(i) + " has vertex index " + std::to_string(index) +
                    " out of range");
  for (const Vector3& p : mesh.vertices) m_impl->magnitude = std::max(m_impl->magnitude, p.cwiseAbs().maxCoeff());
  m_impl->meshes.push_back(mesh);
  return static_cast<std::uint32_t>(m_impl->meshes.size() - 1);
}

void Ray_scene::commit() {
  if (m_impl->committed) return;
  if (m_impl->meshes.empty()) throw Error("ray scene: no mesh to commit");
  m_impl->engine = m_impl->backend == Ray_backend::embree ? detail::make_embree_engine() : detail::make_aabb_tree_engine();
  m_impl->engine->build(m_impl->meshes);
  m_impl->committed = true;
}

bool Ray_scene::committed() const { return m_impl->committed; }
const Triangle_mesh& Ray_scene::mesh(std::uint32_t geometry) const {
  if (geometry >= m_impl->meshes.size()) throw Error("ray scene: unknown geometry id " + std::to_string(geometry));
  return m_impl->meshes[geometry];
}

namespace {
void require_committed(bool committed) {
  if (!committed) throw std::logic_error("ray scene queried before commit()");
}
}  // namespace

std::optional<Ray_hit> Ray_scene::first_hit(const Ray& ray) const {
  require_committed(m_impl->committed);
  return m_impl->engine->first_hit(ray);
}

void Ray_scene::first_hits(std::span<const Ray> rays, std::span<std::optional<Ray_hit>> hits) const {
  require_committed(m_impl->committed);
  if (hits.size() != rays.size()) throw std::logic_error("first_hits: rays and hits differ in size");
  m_impl->engine->first_hits(rays, hits);
}

double Ray_scene::offset(const Ray& ray) const {
  const double magnitude = std::max(m_impl->magnitude, ray.origin.cwiseAbs().maxCoeff());
  const double length = ray.direction.norm();
  return 1e-6 * std::max(magnitude, 1e-30) / length;
}

std::vector<Ray_hit> Ray_scene::all_hits(const Ray& ray, std::size_t max_hits) const {
  require_committed(m_impl->committed);
  std::vector<Ray_hit> hits;
  const double step = offset(ray);
  Ray next = ray;
  while (hits.size() < max_hits) {
    std::optional<Ray_hit> hit = m_impl->engine->first_hit(next);
    if (!hit) break;
    next.t_near = std::max(hit->t, next.t_near) + step;
    hits.push_back(*hit);
    if (!(next.t_near <= next.t_far)) break;
  }
  return hits;
}

bool Ray_scene::occluded(const Ray& ray) const {
  require_committed(m_impl->committed);
  return m_impl->engine->occluded(ray);
}

std::optional<Closest_point> Ray_scene::closest_point(const Vector3& point, double max_distance) const {
  require_committed(m_impl->committed);
  if (!point.allFinite()) throw Error("closest point query: point is not finite");
  return m_impl->engine->closest_point(point, max_distance);
}

void Ray_scene::raw_first_hit_distances(std::span<const Ray> rays, std::span<double> t) const {
  require_committed(m_impl->committed);
  if (t.size() != rays.size()) throw std::logic_error("raw_first_hit_distances: rays and t differ in size");
  m_impl->engine->raw_first_hit_distances(rays, t);
}

}  // namespace poinsot
